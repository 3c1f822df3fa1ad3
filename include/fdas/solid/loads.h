#ifndef fdas_solid_loads_h
#define fdas_solid_loads_h

#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <map>
#include <memory>
#include <set>
#include <string>

namespace fdas
{
  namespace Solid
  {
    /**
     * External loads on a solid (subsection 'Solid/Loads'), all by
     * FunctionParser expressions in the reference coordinates x, y, z and
     * the time t:
     *  - a body force b(X, t) per unit reference volume;
     *  - dead tractions T(X, t) per boundary id, per unit reference area
     *    (first Piola traction: they do not turn with the surface);
     *  - follower pressures p(X, t) per boundary id, acting along the
     *    current normal, -p n da = -p J F^-T N dA (Nanson), with the
     *    tangent of this configuration dependence from Sacado.
     * The first two make a load vector (no tangent); the pressure enters the
     * residual and the tangent cell by cell. The pressure does no work as a
     * potential in general, so the Newton line search accepts its steps by
     * the residual norm.
     */
    template <int dim>
    class Loads
    {
    public:
      /// Declares subsection "Loads" (the handler is inside the solid's).
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Reads subsection "Loads"; @p section names the solid in messages.
      void
      parse_parameters(dealii::ParameterHandler &prm,
                       const std::string        &section);

      /// Stops with an InputError naming the parameter if a load refers to
      /// a boundary id that @p mesh_ids does not contain.
      void
      check_boundary_ids(const std::set<dealii::types::boundary_id> &mesh_ids,
                         const std::string &available) const;

      /// True if a body force or a dead traction is given.
      bool
      has_dead_loads() const
      {
        return body_force || !tractions.empty();
      }

      /// Whether a follower pressure is set (its assembly is not thread-safe:
      /// one FEFaceValues).
      bool
      has_follower_pressures() const
      {
        return !pressures.empty();
      }

      /// Adds the body force and dead tractions at time @p t to @p load
      /// (constrained rows get nothing).
      void
      add_dead_loads(const dealii::DoFHandler<dim>           &dof_handler,
                     const dealii::Mapping<dim>              &mapping,
                     const dealii::AffineConstraints<double> &constraints,
                     const double                             t,
                     dealii::TrilinosWrappers::MPI::Vector   &load) const;

      /**
       * Adds the follower pressure at time @p t on the boundary faces of
       * @p cell to its residual (internal minus external force), and with
       * @p want_tangent its derivative with respect to the cell's dofs
       * @p local_u to @p cell_matrix.
       */
      void
      add_follower_pressure(
        const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
        const dealii::Mapping<dim>                                   &mapping,
        const dealii::Vector<double>                                 &local_u,
        const double                                                  t,
        const bool                  want_tangent,
        dealii::FullMatrix<double> &cell_matrix,
        dealii::Vector<double>     &cell_residual) const;

    private:
      std::string                                  section = "Solid";
      std::unique_ptr<dealii::FunctionParser<dim>> body_force;
      std::map<dealii::types::boundary_id,
               std::unique_ptr<dealii::FunctionParser<dim>>>
        tractions, pressures;
      /// The face values of the pressure faces, made at the first use.
      mutable std::unique_ptr<dealii::FEFaceValues<dim>> face_values;
    };
  } // namespace Solid
} // namespace fdas

#endif
