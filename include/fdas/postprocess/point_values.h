#ifndef fdas_postprocess_point_values_h
#define fdas_postprocess_point_values_h

#include <deal.II/base/point.h>

#include <fdas/postprocess/interface.h>

#include <string>
#include <vector>

namespace fdas
{
  namespace Postprocess
  {
    /**
     * Displacement of named material points of the solid (e.g. the tip A):
     * columns u_x(NAME), u_y(NAME)[, u_z(NAME)].
     */
    template <int dim>
    class PointValues : public Interface<dim>
    {
    public:
      /// Declares "Points".
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      void
      initialize(const Simulator<dim> &simulator) override;

      void
      execute(const Simulator<dim> &simulator, Statistics &statistics) override;

    private:
      std::vector<std::string>        names;
      std::vector<dealii::Point<dim>> points;
      /// Index of the solid that holds each point.
      std::vector<unsigned int> owner;
    };
  } // namespace Postprocess
} // namespace fdas

#endif
