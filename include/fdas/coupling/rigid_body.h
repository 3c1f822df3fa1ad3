#ifndef fdas_coupling_rigid_body_h
#define fdas_coupling_rigid_body_h

#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <deal.II/grid/tria.h>

#include <fdas/coupling/kernel_interpolation.h>
#include <fdas/fluid/navier_stokes_solver.h>
#include <fdas/solid/geometry/mesh_file.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace fdas
{
  namespace Coupling
  {
    /**
     * A rigid body with prescribed velocity in the fluid, enforced by direct
     * forcing (DESIGN.md, "One time step", step 3):
     *   - markers X_m: points of a deal.II mesh of the body, its surface first
     *     moved inwards by 'Retraction' h (any mesh: boundary vertices along
     *     the inward normal, interior by a harmonic extension); surface (the
     *     boundary-face centres, weight = face measure x h; the default),
     *     trapezoidal (the vertices with lumped weights) or Gauss, weights
     * JxW_m;
     *   - before the fluid predictor, lambda^n is spread into the body force;
     *   - after it, delta_lambda = (u_s - u*(X))/dt, lambda += delta_lambda,
     *     u^{n+1} = u* + dt spread(delta_lambda) ('Forcing iterations' times).
     * Hydrodynamic force on the body (the fluid's force on it, nondimensional,
     * density 1):
     *   F = -sum_m lambda_m JxW_m + d/dt (V / sum_m JxW_m) sum_m u_s(X_m)
     * JxW_m, the discrete form of F = -int_B lambda dV + d/dt int_B u dV (V:
     * volume of the body mesh); the torque about 'Center' likewise with (X - c)
     * x . (in 2D the z component).
     */
    template <int dim>
    class RigidBody
    {
    public:
      /// Declares the parameters of one body in the current subsection.
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Reads the current subsection; @p path (e.g. "Fluid/Rigid body 1")
      /// names it in errors.
      void
      parse_parameters(dealii::ParameterHandler &prm, const std::string &path);

      /**
       * Builds the body mesh (cells about 'Marker spacing' times h; a mesh file
       * is refined globally until its cells are that small), the
       * markers and weights, checks that the kernel support of every marker
       * lies inside the grid (InputError otherwise) and computes the weights.
       */
      void
      setup(const Fluid::NavierStokesSolver<dim> &fluid,
            const std::string                    &kernel_name,
            const MPI_Comm                        comm);

      /// Adds the spread multiplier lambda^n to the fluid's body force.
      void
      spread_multiplier(Fluid::NavierStokesSolver<dim> &fluid) const;

      /**
       * After the fluid step to t^{n+1}: the direct-forcing correction of the
       * velocity and the multiplier; computes the force and torque. The
       * caller calls fluid.update_ghosts() once after all bodies.
       */
      void
      correct(Fluid::NavierStokesSolver<dim> &fluid, const double dt);

      /// Force on the body from the fluid (of the last correct()).
      const dealii::Tensor<1, dim> &
      force() const
      {
        return the_force;
      }
      /// Torque about the body's centre (z component in 2D; 3 components in
      /// 3D).
      const dealii::Tensor<1, 3> &
      torque() const
      {
        return the_torque;
      }
      /// Name used in the statistics columns.
      const std::string &
      name() const
      {
        return body_name;
      }
      /// Force coefficient 2 F / (U_ref^2 L_ref).
      double
      coefficient_scale() const
      {
        return 2.0 /
               (reference_velocity * reference_velocity * reference_length);
      }
      /// Factor applied to force and torque columns (dimensional output).
      double
      force_scale() const
      {
        return the_force_scale;
      }
      /// Markers (current positions).
      const std::vector<dealii::Point<dim>> &
      markers() const
      {
        return X;
      }
      /// Marker weights JxW.
      const std::vector<double> &
      weights() const
      {
        return JxW;
      }
      /// Volume of the body mesh (after retraction); the sum of the weights
      /// for volume markers.
      double
      volume() const;
      /// One line describing the body.
      std::string
      description() const;
      /// Largest |u(X_m) - u_s(X_m)| after the correction of the last step
      /// (u^{n+1}).
      double
      slip() const
      {
        return last_slip;
      }

    private:
      void
      reinit_kernels(const Fluid::NavierStokesSolver<dim> &fluid);
      /// Moves the surface of @p tria inwards by @p d (see 'Retraction').
      void
      retract_surface(dealii::Triangulation<dim>           &tria,
                      const double                          d,
                      const Fluid::NavierStokesSolver<dim> &fluid) const;
      /// Whether @p face is part of the body's surface: a boundary face of the
      /// body mesh not lying on a periodic face of the fluid grid (there the
      /// mesh is cut, not bounded).
      bool
      is_surface_face(
        const typename dealii::Triangulation<dim>::face_iterator &face,
        const Fluid::NavierStokesSolver<dim>                     &fluid) const;
      void
      prescribed_velocity(const double                          t,
                          std::vector<std::array<double, dim>> &us) const;

      std::string        path, body_name, shape, quadrature, retraction_text;
      dealii::Point<dim> center;
      double             radius = 0.5, length = 1;
      dealii::Point<dim> lower, upper;
      double             spacing = 0.5, retraction = 0;
      unsigned int       forcing_iterations = 1;
      double             body_volume = 0, inertia_scale = 1;
      double             reference_velocity = 1, reference_length = 1;
      double             the_force_scale = 1;
      Geometry::MeshFile<dim>                      mesh_file;
      std::unique_ptr<dealii::FunctionParser<dim>> velocity_function;
      bool                                         moving   = false;
      MPI_Comm                                     mpi_comm = MPI_COMM_SELF;
      std::string                                  kernel;

      std::vector<dealii::Point<dim>>           X;
      std::vector<double>                       JxW;
      std::array<std::vector<double>, dim>      lambda;
      std::array<KernelInterpolation<dim>, dim> interp;
      dealii::Tensor<1, dim>                    momentum_old;
      bool                                      have_momentum = false;
      dealii::Tensor<1, dim>                    the_force;
      dealii::Tensor<1, 3>                      the_torque, angular_old;
      double                                    last_slip = 0;
    };
  } // namespace Coupling
} // namespace fdas

#endif
