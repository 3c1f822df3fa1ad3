#include <deal.II/base/utilities.h>

#include <fdas/core/input_error.h>
#include <fdas/core/simulator.h>
#include <fdas/postprocess/point_values.h>

namespace fdas
{
  namespace Postprocess
  {
    template <int dim>
    void
    PointValues<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry(
        "Points",
        "",
        dealii::Patterns::Anything(),
        "Named reference points, 'NAME: x, y[, z]' separated by "
        "';', e.g. 'A: 0.6, 0.2'. Each gives columns u_x(NAME), "
        "u_y(NAME)[, u_z(NAME)].");
    }

    template <int dim>
    void
    PointValues<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      const std::string path = "Postprocess/point values/Points";
      for (const auto &entry :
           dealii::Utilities::split_string_list(prm.get("Points"), ';'))
        {
          const auto parts = dealii::Utilities::split_string_list(entry, ':');
          if (parts.size() != 2 || parts[0].empty())
            throw InputError(path,
                             "entry '" + entry +
                               "' is not of the form 'NAME: x, y" +
                               (dim == 3 ? ", z'" : "'"));
          std::vector<double> xs;
          try
            {
              xs = dealii::Utilities::string_to_double(
                dealii::Utilities::split_string_list(parts[1]));
            }
          catch (...)
            {
              throw InputError(path,
                               "coordinates '" + parts[1] +
                                 "' are not numbers");
            }
          if (xs.size() != dim)
            throw InputError(path,
                             "point '" + parts[0] + "' has " +
                               std::to_string(xs.size()) + " coordinates; a " +
                               std::to_string(dim) + "D scene needs " +
                               std::to_string(dim));
          dealii::Point<dim> p;
          for (unsigned int d = 0; d < dim; ++d)
            p[d] = xs[d];
          names.push_back(parts[0]);
          points.push_back(p);
        }
      if (points.empty())
        throw InputError(path,
                         "is empty; give at least one point or remove "
                         "'point values' from the list of postprocessors");
    }

    template <int dim>
    void
    PointValues<dim>::initialize(const Simulator<dim> &sim)
    {
      if (sim.solid() == nullptr)
        throw InputError("Postprocess/List of postprocessors",
                         "'point values' needs a solid");
      // Each point follows the first solid whose reference mesh holds it.
      owner.clear();
      for (const auto &p : points)
        {
          unsigned int i = 0;
          while (i < sim.solids().size() &&
                 sim.solids()[i]->point_displacement(p).empty())
            ++i;
          if (i == sim.solids().size())
            throw InputError("Postprocess/point values/Points",
                             "the point (" + short_string(p[0]) + ", " +
                               short_string(p[1]) +
                               (dim == 3 ? ", " + short_string(p[2]) : "") +
                               ") is not inside " +
                               (sim.solids().size() > 1 ? "any" : "the") +
                               " solid's reference mesh");
          owner.push_back(i);
        }
    }

    template <int dim>
    void
    PointValues<dim>::execute(const Simulator<dim> &sim, Statistics &stats)
    {
      const char *axes[] = {"x", "y", "z"};
      for (unsigned int i = 0; i < points.size(); ++i)
        {
          const auto u = sim.solids()[owner[i]]->point_displacement(points[i]);
          for (unsigned int c = 0; c < dim; ++c)
            stats.add_value(std::string("u_") + axes[c] + "(" + names[i] + ")",
                            u[c]);
        }
    }

    template class PointValues<2>;
    template class PointValues<3>;
  } // namespace Postprocess
} // namespace fdas

FDAS_REGISTER_POSTPROCESSOR(fdas::Postprocess::PointValues,
                            "point values",
                            "displacement of named reference points (probes)")
