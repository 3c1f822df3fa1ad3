#include <deal.II/base/quadrature_lib.h>

#include <deal.II/differentiation/ad.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/tria_accessor.h>
#include <deal.II/grid/tria_iterator.h>

#include <fdas/core/input_error.h>
#include <fdas/core/parsed_function.h>
#include <fdas/solid/loads.h>

#include <Sacado.hpp>

namespace fdas
{
  namespace Solid
  {
    using namespace dealii;

    namespace
    {
      /// "ID: expression[; expression ...] | ID: ..." as a map from id to
      /// the expression text; @p parameter names the entry in messages.
      std::map<types::boundary_id, std::string>
      split_by_boundary_id(const std::string &text,
                           const std::string &parameter)
      {
        std::map<types::boundary_id, std::string> entries;
        for (const auto &entry : Utilities::split_string_list(text, '|'))
          {
            const auto        colon = entry.find(':');
            const std::string id_text =
              colon == std::string::npos ?
                "" :
                Utilities::trim(entry.substr(0, colon));
            if (id_text.empty() ||
                id_text.find_first_not_of("0123456789") != std::string::npos ||
                std::stoul(id_text) > 254)
              throw InputError(parameter,
                               "'" + entry +
                                 "' is not 'boundary id: expression'; write "
                                 "e.g. '1: 0.1*t; 0' (entries separated by "
                                 "'|', ids 0 ... 254)");
            const auto id =
              static_cast<types::boundary_id>(std::stoul(id_text));
            if (entries.count(id))
              throw InputError(parameter,
                               "boundary id " + id_text +
                                 " is listed twice; give one entry per id");
            entries[id] = entry.substr(colon + 1);
          }
        return entries;
      }

      /// The first dim of the ';'-separated expressions of @p text.
      std::string
      vector_expression(const std::string &text,
                        const unsigned int n,
                        const std::string &parameter)
      {
        auto parts = Utilities::split_string_list(text, ';');
        if (parts.size() != n)
          throw InputError(parameter,
                           "'" + text + "' has " +
                             std::to_string(parts.size()) +
                             " component(s); give " + std::to_string(n) +
                             " expressions separated by ';'");
        std::string joined;
        for (const auto &p : parts)
          joined += (joined.empty() ? "" : "; ") + p;
        return joined;
      }
    } // namespace

    template <int dim>
    void
    Loads<dim>::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Loads");
      prm.declare_entry(
        "Body force",
        "",
        Patterns::Anything(),
        "Force per unit reference volume b(X, t): dim expressions in x, y, z "
        "(reference coordinates) and t, separated by ';' (added to gravity). "
        "Empty: none.");
      prm.declare_entry(
        "Dead traction",
        "",
        Patterns::Anything(),
        "Tractions per unit reference area that keep their direction (first "
        "Piola traction, in the reference configuration): entries 'boundary "
        "id: dim expressions in x, y, z, t separated by ;', entries "
        "separated by '|', e.g. '1: 0.1*t; 0 | 3: 0; -1'. Empty: none.");
      prm.declare_entry(
        "Follower pressure",
        "",
        Patterns::Anything(),
        "Pressure p(X, t) normal to the current surface (force -p n da, "
        "pushing into the body for p > 0, with its consistent tangent): "
        "entries 'boundary id: expression in x, y, z, t', separated by '|', "
        "e.g. '0: 10*t'. Empty: none.");
      prm.leave_subsection();
    }

    template <int dim>
    void
    Loads<dim>::parse_parameters(ParameterHandler  &prm,
                                 const std::string &solid_section)
    {
      section = solid_section;
      prm.enter_subsection("Loads");
      const std::string variables =
        FunctionParser<dim>::default_variable_names() + ",t";
      const std::string force = prm.get("Body force");
      if (!Utilities::trim(force).empty())
        body_force = parse_function<dim>(
          "Solid/Loads/Body force",
          vector_expression(force, dim, "Solid/Loads/Body force"),
          dim,
          variables,
          {{"pi", M_PI}},
          true);
      for (const auto &[id, text] :
           split_by_boundary_id(prm.get("Dead traction"),
                                "Solid/Loads/Dead traction"))
        tractions[id] = parse_function<dim>(
          "Solid/Loads/Dead traction",
          vector_expression(text, dim, "Solid/Loads/Dead traction"),
          dim,
          variables,
          {{"pi", M_PI}},
          true);
      for (const auto &[id, text] :
           split_by_boundary_id(prm.get("Follower pressure"),
                                "Solid/Loads/Follower pressure"))
        pressures[id] = parse_function<dim>(
          "Solid/Loads/Follower pressure",
          vector_expression(text, 1, "Solid/Loads/Follower pressure"),
          1,
          variables,
          {{"pi", M_PI}},
          true);
      prm.leave_subsection();
    }

    template <int dim>
    void
    Loads<dim>::check_boundary_ids(const std::set<types::boundary_id> &mesh_ids,
                                   const std::string &available) const
    {
      for (const auto &[name, loads] :
           {std::make_pair("Dead traction", &tractions),
            std::make_pair("Follower pressure", &pressures)})
        for (const auto &entry : *loads)
          if (mesh_ids.count(entry.first) == 0)
            throw InputError(std::string("Solid/Loads/") + name,
                             "boundary id " + std::to_string(entry.first) +
                               " does not exist on this mesh; it has " +
                               available);
    }

    template <int dim>
    void
    Loads<dim>::add_dead_loads(const DoFHandler<dim>           &dof_handler,
                               const Mapping<dim>              &mapping,
                               const AffineConstraints<double> &constraints,
                               const double                     t,
                               TrilinosWrappers::MPI::Vector   &load) const
    {
      const auto                          &fe = dof_handler.get_fe();
      const QGauss<dim>                    quadrature(2);
      const QGauss<dim - 1>                face_quadrature(2);
      FEValues<dim>                        fe_values(mapping,
                              fe,
                              quadrature,
                              update_values | update_quadrature_points |
                                update_JxW_values);
      FEFaceValues<dim>                    fe_face(mapping,
                                fe,
                                face_quadrature,
                                update_values | update_quadrature_points |
                                  update_JxW_values);
      const unsigned int                   n = fe.n_dofs_per_cell();
      Vector<double>                       cell_load(n);
      Vector<double>                       value(dim);
      std::vector<types::global_dof_index> dofs(n);
      if (body_force)
        body_force->set_time(t);
      for (const auto &entry : tractions)
        entry.second->set_time(t);
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            cell_load = 0;
            if (body_force)
              {
                fe_values.reinit(cell);
                for (const unsigned int q :
                     fe_values.quadrature_point_indices())
                  {
                    body_force->vector_value(fe_values.quadrature_point(q),
                                             value);
                    for (unsigned int i = 0; i < n; ++i)
                      cell_load(i) +=
                        value(fe.system_to_component_index(i).first) *
                        fe_values.shape_value(i, q) * fe_values.JxW(q);
                  }
              }
            for (const auto f : cell->face_indices())
              if (cell->face(f)->at_boundary())
                {
                  const auto it = tractions.find(cell->face(f)->boundary_id());
                  if (it == tractions.end())
                    continue;
                  fe_face.reinit(cell, f);
                  for (const unsigned int q :
                       fe_face.quadrature_point_indices())
                    {
                      it->second->vector_value(fe_face.quadrature_point(q),
                                               value);
                      for (unsigned int i = 0; i < n; ++i)
                        cell_load(i) +=
                          value(fe.system_to_component_index(i).first) *
                          fe_face.shape_value(i, q) * fe_face.JxW(q);
                    }
                }
            cell->get_dof_indices(dofs);
            constraints.distribute_local_to_global(cell_load, dofs, load);
          }
      load.compress(VectorOperation::add);
    }

    template <int dim>
    void
    Loads<dim>::add_follower_pressure(
      const typename DoFHandler<dim>::active_cell_iterator &cell,
      const Mapping<dim>                                   &mapping,
      const Vector<double>                                 &local_u,
      const double                                          t,
      const bool                                            want_tangent,
      FullMatrix<double>                                   &cell_matrix,
      Vector<double>                                       &cell_residual) const
    {
      if (pressures.empty() || !cell->at_boundary())
        return;
      using AD              = Sacado::Fad::DFad<double>;
      const auto        &fe = cell->get_fe();
      const unsigned int n  = fe.n_dofs_per_cell();
      // Built once: the solid's mapping and element do not change.
      if (!face_values)
        face_values =
          std::make_unique<FEFaceValues<dim>>(mapping,
                                              fe,
                                              QGauss<dim - 1>(2),
                                              update_values | update_gradients |
                                                update_normal_vectors |
                                                update_quadrature_points |
                                                update_JxW_values);
      FEFaceValues<dim> &fe_face = *face_values;
      std::vector<AD>    u(n);
      for (unsigned int j = 0; j < n; ++j)
        u[j] = want_tangent ? AD(n, j, local_u(j)) : AD(local_u(j));
      for (const auto f : cell->face_indices())
        if (cell->face(f)->at_boundary())
          {
            const auto it = pressures.find(cell->face(f)->boundary_id());
            if (it == pressures.end())
              continue;
            it->second->set_time(t);
            fe_face.reinit(cell, f);
            for (const unsigned int q : fe_face.quadrature_point_indices())
              {
                Tensor<2, dim, AD> F;
                for (unsigned int d = 0; d < dim; ++d)
                  F[d][d] = 1;
                for (unsigned int j = 0; j < n; ++j)
                  {
                    const unsigned int c =
                      fe.system_to_component_index(j).first;
                    const auto grad = fe_face.shape_grad(j, q);
                    for (unsigned int d = 0; d < dim; ++d)
                      F[c][d] += u[j] * grad[d];
                  }
                // Nanson: n da = J F^-T N dA.
                const Tensor<2, dim, AD> cofactor =
                  determinant(F) * transpose(invert(F));
                const Tensor<1, dim, AD> n_da =
                  cofactor * fe_face.normal_vector(q);
                const double p = it->second->value(fe_face.quadrature_point(q));
                const double JxW = fe_face.JxW(q);
                for (unsigned int i = 0; i < n; ++i)
                  {
                    // Residual = internal - external force, external -p n da.
                    const AD r = p *
                                 n_da[fe.system_to_component_index(i).first] *
                                 fe_face.shape_value(i, q) * JxW;
                    cell_residual(i) += r.val();
                    if (want_tangent)
                      for (unsigned int j = 0; j < n; ++j)
                        cell_matrix(i, j) += r.dx(j);
                  }
              }
          }
    }

    template class Loads<2>;
    template class Loads<3>;
  } // namespace Solid
} // namespace fdas
