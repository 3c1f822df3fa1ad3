#include <deal.II/base/utilities.h>

#include <fdas/core/input_error.h>
#include <fdas/core/simulator.h>
#include <fdas/postprocess/reference_comparison.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace fdas
{
  namespace Postprocess
  {
    template <int dim>
    void
    ReferenceComparison<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry(
        "Quantities",
        "",
        dealii::Patterns::Anything(),
        "Entries 'COLUMN OPERATION REFERENCE [TOLERANCE]' separated by ';'. "
        "COLUMN is a statistics column (e.g. u_y(A)), OPERATION one of final, "
        "mean, amplitude, frequency, max, min, range, average; REFERENCE a "
        "number, 'none' or another column (compared with the same OPERATION "
        "on it, e.g. for a symmetry: 'u_y(P) final u_y(Q) 1e-8'). max, min, range (max - min, peak to peak) and "
        "average (the time average by the trapezoidal rule) are over t >= "
        "'Analysis start time'. "
        "With a TOLERANCE the run fails (exit code 4) if the relative error "
        "(the absolute error for a zero reference) exceeds it. "
        "mean and amplitude are (max + min)/2 and (max - min)/2 over the last "
        "full period, frequency counts upward crossings of the mean; "
        "without two such crossings they are undefined: no 'result:' line "
        "but a 'note:' line saying why (and a TOLERANCE then fails).");
      prm.declare_entry(
        "Analysis start time",
        "0",
        dealii::Patterns::Double(0),
        "Only statistics rows at or after this time enter mean, "
        "amplitude, frequency, max and min.");
    }

    template <int dim>
    void
    ReferenceComparison<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      const std::string path = "Postprocess/reference comparison/Quantities";
      for (const auto &entry :
           dealii::Utilities::split_string_list(prm.get("Quantities"), ';'))
        {
          std::istringstream in(entry);
          Quantity           q;
          std::string        ref, tol;
          in >> q.column >> q.operation >> ref >> tol;
          if (!tol.empty())
            {
              try
                {
                  q.tolerance = std::stod(tol);
                }
              catch (...)
                {
                  throw InputError(path,
                                   "tolerance '" + tol + "' is not a number");
                }
              if (ref == "none")
                throw InputError(path,
                                 "entry '" + entry +
                                   "' has a tolerance but no reference");
            }
          const std::vector<std::string> ops = {"final",
                                                "mean",
                                                "amplitude",
                                                "frequency",
                                                "max",
                                                "min",
                                                "range",
                                                "average"};
          if (q.column.empty() || ref.empty() ||
              std::find(ops.begin(), ops.end(), q.operation) == ops.end())
            throw InputError(
              path,
              "entry '" + entry +
                "' is not 'COLUMN OPERATION REFERENCE' with OPERATION "
                "in final|mean|amplitude|frequency|max|min|range|average");
          if (ref != "none")
            {
              // A number, or else another column (the same operation on it):
              // 'u_y(P) final u_y(Q) 1e-8' asserts a symmetry.
              std::size_t end = 0;
              try
                {
                  q.reference = std::stod(ref, &end);
                }
              catch (...)
                {}
              if (!q.reference || end != ref.size())
                {
                  q.reference.reset();
                  q.reference_column = ref;
                }
            }
          quantities.push_back(q);
        }
      if (quantities.empty())
        throw InputError(path,
                         "is empty; list at least one quantity or remove "
                         "'reference comparison' from the postprocessors");
      start_time = prm.get_double("Analysis start time");
    }

    template <int dim>
    std::vector<double>
    ReferenceComparison<dim>::periodic_analysis(const std::vector<double> &t,
                                                const std::vector<double> &y,
                                                const double               t0)
    {
      const double        nan = std::numeric_limits<double>::quiet_NaN();
      std::vector<double> ts, ys;
      for (std::size_t i = 0; i < t.size(); ++i)
        if (t[i] >= t0 - 1e-12)
          {
            ts.push_back(t[i]);
            ys.push_back(y[i]);
          }
      if (ts.size() < 3)
        return {nan, nan, nan};
      const auto [mn, mx]          = std::minmax_element(ys.begin(), ys.end());
      const double             mid = 0.5 * (*mn + *mx);
      std::vector<double>      crossings;
      std::vector<std::size_t> crossing_index;
      for (std::size_t i = 1; i < ts.size(); ++i)
        if (ys[i - 1] < mid && ys[i] >= mid)
          {
            crossings.push_back(ts[i - 1] + (mid - ys[i - 1]) /
                                              (ys[i] - ys[i - 1]) *
                                              (ts[i] - ts[i - 1]));
            crossing_index.push_back(i);
          }
      if (crossings.size() < 2)
        return {nan, nan, nan};
      const double frequency =
        (crossings.size() - 1) / (crossings.back() - crossings.front());
      // Extremes over the last full period.
      const std::size_t a = crossing_index[crossing_index.size() - 2];
      const std::size_t b = crossing_index.back();
      const auto [lo, hi] =
        std::minmax_element(ys.begin() + a - 1, ys.begin() + b + 1);
      return {0.5 * (*hi + *lo), 0.5 * (*hi - *lo), frequency};
    }

    template <int dim>
    double
    ReferenceComparison<dim>::evaluate(const Statistics  &stats,
                                       const std::string &column,
                                       const std::string &operation) const
    {
      if (!stats.has_column(column))
        {
          std::string available;
          for (const auto &n : stats.column_names())
            available += (available.empty() ? "" : ", ") + n;
          throw InputError("Postprocess/reference comparison/Quantities",
                           "no statistics column '" + column +
                             "'; available: " + available);
        }
      const double              nan = std::numeric_limits<double>::quiet_NaN();
      const std::vector<double> t   = stats.column("time");
      const std::vector<double> y   = stats.column(column);
      if (operation == "final")
        return y.back();
      if (operation == "max" || operation == "min" || operation == "range")
        {
          double hi = -std::numeric_limits<double>::infinity(), lo = -hi;
          for (std::size_t i = 0; i < y.size(); ++i)
            if (t[i] >= start_time - 1e-12)
              {
                hi = std::max(hi, y[i]);
                lo = std::min(lo, y[i]);
              }
          if (hi < lo)
            return nan;
          return operation == "max" ? hi : operation == "min" ? lo : hi - lo;
        }
      if (operation == "average")
        {
          // Time average by the trapezoidal rule over the window.
          double integral = 0, length = 0;
          for (std::size_t i = 1; i < y.size(); ++i)
            if (t[i - 1] >= start_time - 1e-12)
              {
                integral += 0.5 * (y[i] + y[i - 1]) * (t[i] - t[i - 1]);
                length += t[i] - t[i - 1];
              }
          return length > 0 ? integral / length : nan;
        }
      const auto p = periodic_analysis(t, y, start_time);
      return (operation == "mean"      ? p[0] :
              operation == "amplitude" ? p[1] :
                                         p[2]);
    }

    template <int dim>
    void
    ReferenceComparison<dim>::finalize(const Simulator<dim> &,
                                       const Statistics &stats,
                                       std::ostream     &out)
    {
      std::string failures;
      for (const auto &q : quantities)
        {
          const double value = evaluate(stats, q.column, q.operation);
          const std::optional<double> reference =
            q.reference_column.empty() ?
              q.reference :
              std::optional<double>(
                evaluate(stats, q.reference_column, q.operation));
          const bool windowed = q.operation == "max" || q.operation == "min" ||
                                q.operation == "range" ||
                                q.operation == "average";
          // An undefined quantity gets no result line, only the reason.
          for (const auto &[column, v] :
               {std::make_pair(q.column, value),
                std::make_pair(q.reference_column,
                               reference ? *reference : 0.)})
            if (std::isnan(v) && windowed)
              out << "note: " << column << " " << q.operation
                  << " is undefined: no statistics rows at t >= " << start_time
                  << " ('Analysis start time' after the end of the run)\n";
            else if (std::isnan(v))
              out << "note: " << column << " " << q.operation
                  << " is undefined: the column has fewer than two upward "
                     "crossings of its mid-range at t >= "
                  << start_time
                  << " (a steady or not yet periodic signal, or too few "
                     "rows); run longer, start the analysis later "
                     "('Analysis start time') or perturb the flow\n";
          const bool defined =
            !std::isnan(value) && !(reference && std::isnan(*reference));
          if (defined)
            {
              std::ostringstream line;
              line << std::setprecision(6) << "result: " << q.column << ' '
                   << q.operation << " = " << value << " reference = ";
              if (reference && *reference != 0)
                line << *reference << " relative_error = "
                     << std::abs(value - *reference) / std::abs(*reference);
              else if (reference)
                line << "0 relative_error = none";
              else
                line << "none relative_error = none";
              out << line.str() << '\n';
            }
          if (q.tolerance)
            {
              const double error =
                (*reference == 0) ?
                  std::abs(value) :
                  std::abs(value - *reference) / std::abs(*reference);
              const bool        ok      = defined && (error <= *q.tolerance);
              const std::string against = q.reference_column.empty() ?
                                            "" :
                                            " against " + q.reference_column;
              out << "check: " << q.column << ' ' << q.operation << against
                  << (*reference == 0 ? " absolute" : " relative")
                  << " error <= " << *q.tolerance << ": "
                  << (ok ? "passed" : "FAILED") << '\n';
              if (!ok)
                {
                  std::ostringstream f;
                  f << std::setprecision(6) << q.column << ' ' << q.operation
                    << " = " << value << " against " << *reference << " (error "
                    << error << ", tolerance " << *q.tolerance << ")";
                  failures += (failures.empty() ? "" : "; ") + f.str();
                }
            }
        }
      if (!failures.empty())
        throw CheckFailed(failures);
    }

    template class ReferenceComparison<2>;
    template class ReferenceComparison<3>;
  } // namespace Postprocess
} // namespace fdas

FDAS_REGISTER_POSTPROCESSOR(
  fdas::Postprocess::ReferenceComparison,
  "reference comparison",
  "benchmark 'result:' lines: final value, mean, amplitude, "
  "frequency of statistics columns against reference values")
