#ifndef fdas_solid_geometry_extruded_disk_h
#define fdas_solid_geometry_extruded_disk_h

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>

#include <cmath>

namespace fdas
{
  namespace Geometry
  {
    /**
     * The disk of @p radius in the (x, y) plane, refined @p n_refinements
     * times with the ball's manifolds (rim vertices on the circle), flattened
     * to one level for p4est and extruded to [0, @p height] along z in
     * @p n_layers layers. Boundary ids from the face position: 2 at z = 0,
     * 3 at z = height, 0 on the rim (not extrude's "next free id"); flat
     * manifolds. Shared by the disk and the bell (which maps it onto the
     * ellipsoid).
     */
    inline void
    create_extruded_disk(const double              radius,
                         const unsigned int        n_refinements,
                         const unsigned int        n_layers,
                         const double              height,
                         dealii::Triangulation<3> &extruded)
    {
      using namespace dealii;
      Triangulation<2> ball;
      GridGenerator::hyper_ball(ball, Point<2>(), radius);
      ball.refine_global(n_refinements);
      Triangulation<2> flat;
      GridGenerator::flatten_triangulation(ball, flat);
      GridGenerator::extrude_triangulation(flat,
                                           n_layers + 1,
                                           height,
                                           extruded);
      for (const auto &cell : extruded.active_cell_iterators())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary())
            {
              const double z = face->center()[2];
              face->set_boundary_id(std::abs(z) < 1e-10 * height          ? 2 :
                                    std::abs(z - height) < 1e-10 * height ? 3 :
                                                                            0);
            }
      extruded.set_all_manifold_ids(numbers::flat_manifold_id);
    }
  } // namespace Geometry
} // namespace fdas

#endif
