#ifndef fdas_coupling_rigid_body_h
#define fdas_coupling_rigid_body_h

#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <deal.II/grid/tria.h>

#include <fdas/coupling/immersed_body.h>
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
     * forcing (ImmersedBody; DESIGN.md, "One time step", step 3):
     *   - markers X_m: points of a deal.II mesh of the body, its surface first
     *     moved inwards by 'Retraction' h (any mesh: boundary vertices along
     *     the inward normal, interior by a harmonic extension); surface (the
     *     boundary-face centres, weight = face measure x h; the default),
     *     trapezoidal (the vertices with lumped weights) or Gauss, weights
     *     JxW_m; every rank holds every n-th marker;
     *   - a moving body first goes to X^(n+1) = X^n + dt u_s(X^n, t^(n+1))
     *     (advance()), and its slip is removed there;
     *   - force and torque as ImmersedBody, with s = V / sum_m JxW_m (V: the
     *     volume of the body mesh; surface markers do not fill the body).
     */
    template <int dim>
    class RigidBody : public ImmersedBody<dim>
    {
    public:
      /// Declares the parameters of one body in the current subsection.
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Reads the current subsection; @p path (e.g. "Rigid bodies/Body 1")
      /// names it in errors.
      void
      parse_parameters(dealii::ParameterHandler &prm, const std::string &path);

      /**
       * Builds the body mesh (cells about 'Marker spacing' times h; a mesh file
       * is refined globally until its cells are that small), the markers and
       * weights, and checks that the kernel support of every marker lies
       * inside the grid (InputError otherwise).
       */
      void
      setup(const Fluid::NavierStokesSolver<dim> &fluid,
            const std::string                    &default_kernel) override;

      /// A moving body moves its markers to t^(n+1).
      void
      advance(const Fluid::NavierStokesSolver<dim> &fluid,
              const unsigned int                    step,
              const double                          dt) override;

      /// Volume of the body mesh (after retraction).
      double
      volume() const
      {
        return body_volume;
      }

      /// One line describing the body.
      std::string
      description() const override;

      /// The prescribed velocity at the body's centre (zero if fixed).
      dealii::Tensor<1, dim>
      center_of_mass_velocity(const double t) const override;

      /// Adds the torque centre (it moves with the body).
      void
      save_checkpoint(OutputArchive &ar) const override;

      /// Reads it back.
      void
      load_checkpoint(InputArchive &ar) override;

    protected:
      void
      target_velocity(const Fluid::NavierStokesSolver<dim> &fluid,
                      const double                          dt,
                      std::vector<dealii::Tensor<1, dim>>  &us) const override;

      dealii::Point<dim>
      torque_center() const override
      {
        return center;
      }

      double
      inertia_scale() const override
      {
        return the_inertia_scale;
      }

    private:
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
      /// u_s at the markers at time @p t.
      void
      prescribed_velocity(const double                         t,
                          std::vector<dealii::Tensor<1, dim>> &us) const;

      std::string             shape, quadrature, retraction_text;
      dealii::Point<dim>      center;
      double                  radius = 0.5, length = 1;
      dealii::Point<dim>      lower, upper;
      double                  spacing = 0.5, retraction = 0;
      double                  body_volume = 0, the_inertia_scale = 1;
      Geometry::MeshFile<dim> mesh_file;
      std::unique_ptr<dealii::FunctionParser<dim>> velocity_function;
      bool                                         moving = false;
    };
  } // namespace Coupling
} // namespace fdas

#endif
