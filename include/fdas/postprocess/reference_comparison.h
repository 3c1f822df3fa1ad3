#ifndef fdas_postprocess_reference_comparison_h
#define fdas_postprocess_reference_comparison_h

#include <fdas/postprocess/interface.h>

#include <optional>
#include <string>
#include <vector>

namespace fdas
{
  namespace Postprocess
  {
    /**
     * Benchmark result lines at the end of a run:
     * "result: <quantity> = <value> reference = <value> relative_error =
     * <value>". Each quantity is an operation on a statistics column: final
     * value, mean / amplitude (Turek-Hron: (max +- min)/2 over the last period)
     * or frequency (from upward crossings of the mean), after a start time.
     */
    template <int dim>
    class ReferenceComparison : public Interface<dim>
    {
    public:
      /// Declares "Quantities" and "Analysis start time".
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      void
      execute(const Simulator<dim> &, Statistics &) override
      {}

      void
      finalize(const Simulator<dim> &simulator,
               const Statistics     &statistics,
               std::ostream         &out) override;

      /// Mean, amplitude and frequency of a periodic signal after @p t0
      /// (mean and amplitude over the last full period). NaN if fewer than
      /// two periods.
      static std::vector<double>
      periodic_analysis(const std::vector<double> &t,
                        const std::vector<double> &y,
                        const double               t0);

    private:
      /// OPERATION on a column over the analysis window; NaN where it is
      /// undefined. An unknown column is an InputError.
      double
      evaluate(const Statistics  &statistics,
               const std::string &column,
               const std::string &operation) const;

      struct Quantity
      {
        std::string           column;
        std::string           operation;
        std::optional<double> reference;
        /// Set instead of @p reference: the reference is this column.
        std::string           reference_column;
        std::optional<double> tolerance;
      };
      std::vector<Quantity> quantities;
      double                start_time = 0;
    };
  } // namespace Postprocess
} // namespace fdas

#endif
