#include <deal.II/base/mpi.h>

#include <fdas/core/input_error.h>
#include <fdas/core/simulator.h>
#include <fdas/coupling/kernel_interpolation.h>
#include <fdas/postprocess/interface.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fdas
{
  namespace Postprocess
  {
    /**
     * Maximum deviation of velocity profiles from tabulated values (e.g. Ghia,
     * Ghia & Shin 1982 for the lid-driven cavity). The file has rows
     * 'LINE, coordinate, value': LINE u_vertical (u on the vertical line
     * x = 'Vertical line x' at y = coordinate) or v_horizontal (v on the line
     * y = 'Horizontal line y' at x = coordinate); '#' starts a comment. Points
     * on the boundary of the box (the boundary data) are skipped. The
     * velocity is interpolated with the linear hat kernel. Column:
     * max_profile_deviation (in units of the velocity scale).
     */
    template <int dim>
    class ProfileDeviation : public Interface<dim>
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.declare_entry(
          "Reference file",
          "tests/data/ghia_re100.csv",
          dealii::Patterns::Anything(),
          "Table 'LINE, coordinate, value' (relative paths: to the working "
          "directory, else to the fdas source directory).");
        prm.declare_entry("Vertical line x",
                          "0.5",
                          dealii::Patterns::Double(),
                          "x of the u_vertical line.");
        prm.declare_entry("Horizontal line y",
                          "0.5",
                          dealii::Patterns::Double(),
                          "y of the v_horizontal line.");
      }

      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        std::string file = prm.get("Reference file");
        if (!std::filesystem::exists(file) &&
            std::filesystem::path(file).is_relative())
          file = std::string(FDAS_SOURCE_DIR) + "/" + file;
        std::ifstream in(file);
        if (!in)
          throw InputError("Postprocess/profile deviation/Reference file",
                           "cannot open '" + prm.get("Reference file") + "'");
        const double xv = prm.get_double("Vertical line x"),
                     yh = prm.get_double("Horizontal line y");
        std::string line;
        while (std::getline(in, line))
          {
            if (line.empty() || line[0] == '#')
              continue;
            std::stringstream s(line);
            std::string       name, a, b;
            std::getline(s, name, ',');
            std::getline(s, a, ',');
            std::getline(s, b, ',');
            const unsigned int c = (name == "u_vertical"   ? 0 :
                                    name == "v_horizontal" ? 1 :
                                                             99);
            if (c == 99)
              throw InputError(
                "Postprocess/profile deviation/Reference file",
                "line '" + line +
                  "': the first entry must be u_vertical or v_horizontal");
            dealii::Point<dim> p;
            p[0] = (c == 0 ? xv : std::stod(a));
            p[1] = (c == 0 ? std::stod(a) : yh);
            if constexpr (dim == 3)
              p[2] = 0.5;
            points[c].push_back(p);
            values[c].push_back(std::stod(b));
          }
      }

      void
      initialize(const Simulator<dim> &sim) override
      {
        const auto *fluid = sim.fluid();
        if (fluid == nullptr)
          throw InputError(
            "Postprocess/List of postprocessors",
            "'profile deviation' needs the fluid; set 'Enable fluid = true'");
        // Keep the interior points only (the end points are the boundary data).
        for (unsigned int c = 0; c < 2; ++c)
          {
            std::vector<dealii::Point<dim>> p;
            std::vector<double>             v;
            for (std::size_t i = 0; i < points[c].size(); ++i)
              {
                bool inside = true;
                for (unsigned int a = 0; a < dim; ++a)
                  {
                    const double lo = fluid->grid().origin()[a],
                                 hi = lo + fluid->grid().length(a);
                    const double x  = points[c][i][a];
                    inside &= (x > lo + 1e-12 && x < hi - 1e-12);
                  }
                if (inside)
                  {
                    p.push_back(points[c][i]);
                    v.push_back(values[c][i]);
                  }
              }
            points[c] = p;
            values[c] = v;
          }
      }

      void
      execute(const Simulator<dim> &sim, Statistics &stats) override
      {
        double dev = 0;
        for (unsigned int c = 0; c < 2; ++c)
          {
            if (points[c].empty())
              continue;
            Coupling::KernelInterpolation<dim> interp;
            interp.select_kernel("linear hat");
            interp.reinit(sim.fluid()->lattice(c),
                          points[c],
                          sim.communicator());
            std::vector<double> u;
            interp.interpolate(sim.fluid()->velocity(c), u);
            for (std::size_t i = 0; i < u.size(); ++i)
              dev = std::max(dev, std::abs(u[i] - values[c][i]));
          }
        stats.add_value("max_profile_deviation", dev);
      }

    private:
      std::array<std::vector<dealii::Point<dim>>, 2> points;
      std::array<std::vector<double>, 2>             values;
    };
  } // namespace Postprocess
} // namespace fdas

FDAS_REGISTER_POSTPROCESSOR(
  fdas::Postprocess::ProfileDeviation,
  "profile deviation",
  "maximum deviation of velocity profiles on a vertical and a horizontal "
  "line from a table (Ghia et al. for the cavity): max_profile_deviation")
