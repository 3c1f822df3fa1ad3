#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/utilities.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>

#include <fdas/core/input_error.h>
#include <fdas/core/parameter_lists.h>
#include <fdas/core/parsed_function.h>
#include <fdas/coupling/rigid_body.h>

#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

namespace fdas
{
  namespace Coupling
  {
    using namespace dealii;

    namespace
    {
      std::string
      vars(const int dim)
      {
        return dim == 2 ? "x,y,t" : "x,y,z,t";
      }

      // Offset (in h) of the effective no-slip surface outside the outermost
      // markers, measured on plane Couette flow over an immersed wall 19.2 h
      // thick with 'Marker spacing' 0.5, averaged over 8 positions of the wall
      // relative to the grid (doc/validation_fluid.md). Columns: surface,
      // trapezoidal, gauss.
      double
      calibrated_retraction(const std::string &kernel,
                            const std::string &quadrature)
      {
        const std::map<std::string, std::array<double, 3>> table = {
          {"linear hat", {{0.16, 0.25, 0.15}}},
          {"smoothed 2-point", {{0.22, 0.32, 0.21}}},
          {"Peskin 4-point", {{0.35, 0.58, 0.48}}}};
        const auto it = table.find(kernel);
        if (it == table.end())
          throw InputError("Coupling/Delta kernel",
                           "no calibrated 'Retraction' for the kernel '" +
                             kernel +
                             "': set 'Retraction' of the rigid bodies to a "
                             "number (calibrate it on immersed-wall Couette "
                             "flow, tests/fluid_scene_couette_wall.prm)");
        return it->second[quadrature == "surface"     ? 0 :
                          quadrature == "trapezoidal" ? 1 :
                                                        2];
      }

      // Largest edge-like size of the cells of a mesh.
      template <int dim>
      double
      cell_size(const Triangulation<dim> &tria)
      {
        return GridTools::maximal_cell_diameter(tria) / std::sqrt(double(dim));
      }
    } // namespace


    template <int dim>
    void
    RigidBody<dim>::declare_parameters(ParameterHandler &prm)
    {
      ImmersedBody<dim>::declare_common_parameters(prm, "body");
      prm.declare_entry(
        "Shape",
        "disk",
        Patterns::Selection("disk|box|mesh file"),
        "disk: a circle (2D) or a cylinder along z (3D; length 'Length') "
        "around 'Center' with radius 'Radius', meshed by "
        "GridGenerator::hyper_ball and refined; box: the box between 'Lower "
        "corner' and 'Upper corner', subdivided; mesh file: the gmsh mesh of "
        "subsection 'Mesh file' (quadrilaterals / hexahedra), refined globally "
        "(straight edges) until its cells are at most 'Marker spacing' h.");
      prm.enter_subsection("Mesh file");
      Geometry::MeshFile<dim>::declare_parameters(prm);
      prm.leave_subsection();
      prm.declare_entry(
        "Center",
        zero_list(dim),
        list_of_doubles(dim),
        "Centre of a disk / cylinder; the point about which the torque is reported "
        "(for a box or a mesh file too).");
      prm.declare_entry("Radius",
                        "0.5",
                        Patterns::Double(0),
                        "Radius of a disk / cylinder.");
      prm.declare_entry(
        "Length",
        "1",
        Patterns::Double(0),
        "3D disk: length of the cylinder along z (centred on 'Center').");
      prm.declare_entry("Lower corner",
                        zero_list(dim),
                        list_of_doubles(dim),
                        "Box: lower corner.");
      prm.declare_entry("Upper corner",
                        dim == 2 ? "1, 1" : "1, 1, 1",
                        list_of_doubles(dim),
                        "Box: upper corner.");
      prm.declare_entry(
        "Marker spacing",
        "0.5",
        Patterns::Double(0.05, 2),
        "Largest cell size of the body mesh in units of the grid spacing h "
        "(the disk mesh is refined globally until it is reached).");
      prm.declare_entry(
        "Retraction",
        "calibrated",
        Patterns::Anything(),
        "A number r in [0, 2], or 'calibrated'. Moves the body's surface "
        "inwards by r h (h: the fluid grid spacing) before placing the markers: "
        "every boundary vertex of the body mesh moves along its inward normal "
        "(at a corner so that every adjacent face moves by r h) and the interior "
        "vertices follow by a Laplace (harmonic) extension of that displacement, "
        "so this works for any body mesh. Faces on a periodic face of the fluid "
        "grid are cuts, not surfaces, and do not move. Why: the delta kernel "
        "smears the forcing beyond the markers, so the no-slip surface that the "
        "fluid sees lies outside them by a fixed fraction of h (a first-order "
        "error in h of every force). 'calibrated' uses the offset measured on "
        "plane Couette flow over an immersed wall 19 h thick ('Marker spacing' "
        "0.5; doc/validation_fluid.md, test fluid_scene_couette_wall): surface "
        "markers 0.16 (linear hat), 0.22 (smoothed 2-point), 0.35 (Peskin "
        "4-point); trapezoidal 0.25, 0.32, 0.58; gauss 0.15, 0.21, 0.48. 0: "
        "markers on the true surface.");
      prm.declare_entry(
        "Quadrature",
        "surface",
        Patterns::Selection("trapezoidal|gauss|surface"),
        "Markers: trapezoidal = the mesh vertices with lumped weights (the "
        "paper's choice), gauss = the 2^dim Gauss points of every cell; weights "
        "JxW. surface = one layer on the body surface (Uhlmann 2005): the "
        "centres of the boundary faces of the body mesh, weight = face measure "
        "times h (faces on a periodic face of the grid are skipped); the fluid "
        "inside is left free and the force's inertia term uses the body "
        "volume.");
      prm.declare_entry(
        "Velocity",
        dim == 2 ? "0; 0" : "0; 0; 0",
        Patterns::Anything(),
        "Prescribed velocity u_s(x, y, [z,] t) of the body (dim expressions separated "
        "by ';'); the markers move with it. 0 for a fixed obstacle.");
    }


    template <int dim>
    void
    RigidBody<dim>::parse_parameters(ParameterHandler  &prm,
                                     const std::string &p)
    {
      this->parse_common_parameters(prm, p);
      const std::string &path = this->path;
      shape                   = prm.get("Shape");
      quadrature              = prm.get("Quadrature");
      if (shape == "mesh file")
        {
          prm.enter_subsection("Mesh file");
          mesh_file.set_parameter_path(path + "/Mesh file");
          mesh_file.parse_parameters(prm); // reads the file: errors now
          prm.leave_subsection();
        }
      center          = get_point<dim>(prm, "Center");
      radius          = prm.get_double("Radius");
      length          = prm.get_double("Length");
      lower           = get_point<dim>(prm, "Lower corner");
      upper           = get_point<dim>(prm, "Upper corner");
      spacing         = prm.get_double("Marker spacing");
      retraction_text = prm.get("Retraction");
      if (retraction_text != "calibrated")
        {
          try
            {
              std::size_t end = 0;
              retraction      = std::stod(retraction_text, &end);
              if (end != retraction_text.size())
                throw std::invalid_argument("trailing characters");
            }
          catch (...)
            {
              throw InputError(path + "/Retraction",
                               "must be a number or 'calibrated', got '" +
                                 retraction_text + "'");
            }
          if (!(retraction >= 0 && retraction <= 2))
            throw InputError(path + "/Retraction",
                             "must lie in [0, 2] (grid spacings), got '" +
                               retraction_text + "'");
        }
      if (shape == "disk" && !(radius > 0))
        throw InputError(path + "/Radius", "must be positive");
      if (shape == "box")
        for (unsigned int d = 0; d < dim; ++d)
          if (!(upper[d] > lower[d]))
            throw InputError(path + "/Upper corner",
                             "must exceed 'Lower corner' in every component");

      const std::string expr = prm.get("Velocity");
      velocity_function      = parse_function<dim>(
        path + "/Velocity", expr, dim, vars(dim), {{"pi", M_PI}}, true);
      moving = false;
      for (const auto &s : Utilities::split_string_list(expr, ';'))
        if (s != "0" && s != "0.0" && s != "0.")
          moving = true;
    }


    template <int dim>
    void
    RigidBody<dim>::setup(const Fluid::NavierStokesSolver<dim> &fluid,
                          const std::string                    &default_kernel)
    {
      this->select_kernel(default_kernel);
      const double h      = fluid.grid().h();
      const double target = spacing * h;
      if (retraction_text == "calibrated")
        retraction = calibrated_retraction(this->kernel, quadrature);
      std::vector<Point<dim>> X;
      std::vector<double>     JxW;

      Triangulation<dim> tria;
      if (shape == "disk")
        {
          if constexpr (dim == 2)
            {
              GridGenerator::hyper_ball(tria, center, radius);
              while (cell_size(tria) > target)
                tria.refine_global(1);
            }
          else
            {
              Triangulation<2> disk, flat;
              GridGenerator::hyper_ball(disk,
                                        Point<2>(center[0], center[1]),
                                        radius);
              while (cell_size(disk) > target)
                disk.refine_global(1);
              GridGenerator::flatten_triangulation(disk, flat);
              const unsigned int slices =
                std::max(2u, unsigned(std::ceil(length / target)) + 1);
              GridGenerator::extrude_triangulation(flat, slices, length, tria);
              Tensor<1, dim> shift;
              shift[2] = center[2] - 0.5 * length;
              GridTools::shift(shift, tria);
            }
        }
      else if (shape == "mesh file")
        {
          mesh_file.create_coarse_mesh(tria);
          while (cell_size(tria) > target)
            tria.refine_global(1);
        }
      else
        {
          std::vector<unsigned int> rep(dim);
          for (unsigned int d = 0; d < dim; ++d)
            rep[d] =
              std::max(1u, unsigned(std::ceil((upper[d] - lower[d]) / target)));
          GridGenerator::subdivided_hyper_rectangle(tria, rep, lower, upper);
        }
      if (retraction > 0)
        retract_surface(tria, retraction * h, fluid);

      // Markers and weights.
      X.clear();
      JxW.clear();
      const FE_Q<dim>      fe(1);
      const MappingQ1<dim> mapping;
      if (quadrature == "surface")
        {
          for (const auto &cell : tria.active_cell_iterators())
            for (const unsigned int f : cell->face_indices())
              if (is_surface_face(cell->face(f), fluid))
                {
                  const auto face = cell->face(f);
                  X.push_back(face->center());
                  JxW.push_back(face->measure() * h);
                }
        }
      else if (quadrature == "gauss")
        {
          const QGauss<dim> q(2);
          FEValues<dim>     fev(mapping,
                            fe,
                            q,
                            update_quadrature_points | update_JxW_values);
          for (const auto &cell : tria.active_cell_iterators())
            {
              fev.reinit(cell);
              for (unsigned int i = 0; i < q.size(); ++i)
                {
                  X.push_back(fev.quadrature_point(i));
                  JxW.push_back(fev.JxW(i));
                }
            }
        }
      else
        {
          const QTrapezoid<dim>               q;
          FEValues<dim>                       fev(mapping,
                            fe,
                            q,
                            update_quadrature_points | update_JxW_values);
          std::map<unsigned int, std::size_t> marker_of_vertex;
          for (const auto &cell : tria.active_cell_iterators())
            {
              fev.reinit(cell);
              for (unsigned int i = 0; i < q.size(); ++i)
                {
                  // Trapezoidal points are the vertices; match them by
                  // position.
                  unsigned int vi = numbers::invalid_unsigned_int;
                  for (const unsigned int v : cell->vertex_indices())
                    if (cell->vertex(v).distance(fev.quadrature_point(i)) <
                        1e-10 * (h + radius))
                      vi = cell->vertex_index(v);
                  AssertThrow(vi != numbers::invalid_unsigned_int,
                              ExcInternalError());
                  auto it = marker_of_vertex.find(vi);
                  if (it == marker_of_vertex.end())
                    {
                      marker_of_vertex[vi] = X.size();
                      X.push_back(fev.quadrature_point(i));
                      JxW.push_back(fev.JxW(i));
                    }
                  else
                    JxW[it->second] += fev.JxW(i);
                }
            }
        }

      body_volume       = GridTools::volume(tria, mapping);
      double weight_sum = 0;
      for (const double w : JxW)
        weight_sum += w;
      the_inertia_scale = body_volume / weight_sum;

      // A body through a periodic face (e.g. a channel wall): wrap the
      // markers into the box and merge the images that then coincide.
      {
        const double eps = 1e-8 * h;
        for (unsigned int a = 0; a < dim; ++a)
          if (fluid.boundary_type(2 * a) == Fluid::BoundaryType::periodic)
            {
              const double lo = fluid.grid().origin()[a],
                           hi = lo + fluid.grid().length(a);
              std::vector<std::size_t> seam;
              for (std::size_t m = 0; m < X.size(); ++m)
                if (std::abs(X[m][a] - lo) < eps)
                  seam.push_back(m);
              std::vector<bool> drop(X.size(), false);
              for (std::size_t m = 0; m < X.size(); ++m)
                if (std::abs(X[m][a] - hi) < eps)
                  {
                    Point<dim> image = X[m];
                    image[a]         = lo;
                    for (const std::size_t k : seam)
                      if (X[k].distance(image) < eps)
                        {
                          JxW[k] += JxW[m];
                          drop[m] = true;
                          break;
                        }
                    if (!drop[m])
                      X[m] = image;
                  }
              std::size_t n = 0;
              for (std::size_t m = 0; m < X.size(); ++m)
                if (!drop[m])
                  {
                    X[n]     = X[m];
                    JxW[n++] = JxW[m];
                  }
              X.resize(n);
              JxW.resize(n);
            }
      }

      // Every rank holds every n-th marker (the exchange sends them to the
      // slabs their kernel touches).
      {
        const unsigned int n = Utilities::MPI::n_mpi_processes(
                             fluid.communicator()),
                           rank = Utilities::MPI::this_mpi_process(
                             fluid.communicator());
        std::vector<Point<dim>> mine;
        std::vector<double>     mine_w;
        for (std::size_t m = rank; m < X.size(); m += n)
          {
            mine.push_back(X[m]);
            mine_w.push_back(JxW[m]);
          }
        this->set_markers(fluid, std::move(mine), std::move(mine_w));
      }
      // Every marker's kernel support inside the grid (non-periodic axes),
      // every marker inside the box (periodic axes).
      this->check_inside_grid(fluid,
                              shape == "disk" ? this->path + "/Center" :
                              shape == "box"  ? this->path + "/Lower corner" :
                                                this->path +
                                                 "/Mesh file/File name");
    }


    template <int dim>
    bool
    RigidBody<dim>::is_surface_face(
      const typename Triangulation<dim>::face_iterator &face,
      const Fluid::NavierStokesSolver<dim>             &fluid) const
    {
      if (!face->at_boundary())
        return false;
      const double eps = 1e-8 * fluid.grid().h();
      for (unsigned int a = 0; a < dim; ++a)
        if (fluid.boundary_type(2 * a) == Fluid::BoundaryType::periodic)
          for (const double plane :
               {fluid.grid().origin()[a],
                fluid.grid().origin()[a] + fluid.grid().length(a)})
            {
              bool all = true;
              for (const unsigned int i : face->vertex_indices())
                all = all && std::abs(face->vertex(i)[a] - plane) < eps;
              if (all)
                return false;
            }
      return true;
    }


    template <int dim>
    void
    RigidBody<dim>::retract_surface(
      Triangulation<dim>                   &tria,
      const double                          d,
      const Fluid::NavierStokesSolver<dim> &fluid) const
    {
      // Outward unit normals of the boundary faces at each boundary vertex
      // (faces on a periodic face of the grid are cuts, not surfaces).
      std::map<unsigned int, std::vector<Tensor<1, dim>>> normals;
      for (const auto &cell : tria.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          if (is_surface_face(cell->face(f), fluid))
            {
              const auto              face = cell->face(f);
              std::vector<Point<dim>> v;
              for (const unsigned int i : face->vertex_indices())
                v.push_back(face->vertex(i));
              Tensor<1, dim> n;
              if constexpr (dim == 2)
                {
                  n[0] = v[1][1] - v[0][1];
                  n[1] = v[0][0] - v[1][0];
                }
              else
                n = cross_product_3d(v[3] - v[0], v[2] - v[1]);
              if (n * (face->center() - cell->center()) < 0)
                n = -n;
              n /= n.norm();
              for (const unsigned int i : face->vertex_indices())
                normals[face->vertex_index(i)].push_back(n);
            }

      // Move each boundary vertex by d along the mean normal, scaled so that
      // the mean normal distance to its faces is d (at a right-angled corner
      // every face moves by d); the interior follows harmonically.
      std::map<unsigned int, Point<dim>> new_points;
      for (const auto &[vertex, ns] : normals)
        {
          Tensor<1, dim> nv;
          for (const auto &n : ns)
            nv += n;
          if (!(nv.norm() > 1e-6 * ns.size()))
            throw InputError(this->path + "/Retraction",
                             "the body mesh has a vertex whose surface normals "
                             "cancel (a zero-thickness part): set 0");
          nv /= nv.norm();
          double c = 0;
          for (const auto &n : ns)
            c += nv * n;
          c /= ns.size();
          new_points[vertex] = tria.get_vertices()[vertex] - (d / c) * nv;
        }
      GridTools::laplace_transform(new_points, tria);

      // Every cell keeps a positive Jacobian (the mesh did not fold over).
      const FE_Q<dim>       fe(1);
      const MappingQ1<dim>  mapping;
      const QTrapezoid<dim> q;
      FEValues<dim>         fev(mapping, fe, q, update_jacobians);
      for (const auto &cell : tria.active_cell_iterators())
        {
          fev.reinit(cell);
          for (unsigned int i = 0; i < q.size(); ++i)
            if (!(fev.jacobian(i).determinant() > 0))
              {
                std::ostringstream s;
                s << "moving the surface of body '" << this->body_name
                  << "' inwards by " << d << " (" << retraction
                  << " h) inverts its mesh: the body is thinner than twice "
                     "that somewhere; lower 'Retraction'";
                throw InputError(this->path + "/Retraction", s.str());
              }
        }
    }


    template <int dim>
    std::string
    RigidBody<dim>::description() const
    {
      std::ostringstream s;
      s << std::setprecision(4) << "rigid body '" << this->body_name
        << "': " << shape << ", " << this->n_markers() << ' ' << quadrature
        << " markers, volume " << volume() << ", kernel '" << this->kernel
        << "'";
      if (retraction > 0)
        s << " (surface retracted by " << retraction << " h)";
      if (this->forcing_iterations > 1)
        s << ", " << this->forcing_iterations << " forcing iterations";
      s << (moving ? ", prescribed motion" : ", fixed");
      return s.str();
    }


    template <int dim>
    void
    RigidBody<dim>::prescribed_velocity(const double                 t,
                                        std::vector<Tensor<1, dim>> &us) const
    {
      const auto &X = this->X;
      us.assign(X.size(), Tensor<1, dim>());
      if (!moving)
        return;
      velocity_function->set_time(t);
      for (std::size_t m = 0; m < X.size(); ++m)
        for (unsigned int c = 0; c < dim; ++c)
          us[m][c] = velocity_function->value(X[m], c);
    }


    template <int dim>
    Tensor<1, dim>
    RigidBody<dim>::center_of_mass_velocity(const double t) const
    {
      Tensor<1, dim> U;
      if (moving)
        {
          velocity_function->set_time(t);
          for (unsigned int c = 0; c < dim; ++c)
            U[c] = velocity_function->value(center, c);
        }
      return U;
    }


    template <int dim>
    void
    RigidBody<dim>::advance(const Fluid::NavierStokesSolver<dim> &fluid,
                            const unsigned int,
                            const double dt)
    {
      // A moving body goes to X^(n+1) first, and the slip is removed there:
      // u^(n+1) = u_s at the body's position at t^(n+1), and the multiplier
      // is spread next step from the points where it was computed.
      if (!moving)
        return;
      std::vector<Tensor<1, dim>> us;
      prescribed_velocity(fluid.time(), us);
      std::vector<Point<dim>> X = this->X;
      Tensor<1, dim>          mean;
      for (std::size_t m = 0; m < X.size(); ++m)
        {
          X[m] += dt * us[m];
          mean += us[m] * this->JxW[m];
        }
      for (unsigned int c = 0; c < dim; ++c)
        mean[c] = Utilities::MPI::sum(mean[c], fluid.communicator());
      center += dt * mean * the_inertia_scale / volume();
      this->move_markers(std::move(X));
    }


    template <int dim>
    void
    RigidBody<dim>::target_velocity(const Fluid::NavierStokesSolver<dim> &fluid,
                                    const double,
                                    std::vector<Tensor<1, dim>> &us) const
    {
      prescribed_velocity(fluid.time(), us);
    }


    template <int dim>
    void
    RigidBody<dim>::save_checkpoint(OutputArchive &ar) const
    {
      ImmersedBody<dim>::save_checkpoint(ar);
      ar &center;
    }


    template <int dim>
    void
    RigidBody<dim>::load_checkpoint(InputArchive &ar)
    {
      ImmersedBody<dim>::load_checkpoint(ar);
      ar &center;
    }


    template class RigidBody<2>;
    template class RigidBody<3>;
  } // namespace Coupling
} // namespace fdas
