// Cost of one fluid step and of its parts, with the bare FFTW transforms the
// step performs and the interpolation/spreading of a body of the paper's size,
// measured in the same run (doc/fluid_performance.md, written by
// fluid_step_cost.py).
//   make fluid_step_cost && [mpirun -np 2] ./benchmarks/fluid_step_cost
//     [--grids 128x128,256x256,32x32x32,...] [--cases periodic,walls,channel]
//     [--blocks B] [--seconds S] [--fftw-threads T]
// Prints one "result:" line per grid and case (key=value, times in ms).
//
// Per grid: the solver is made with the scenes' defaults (FFTW_MEASURE, one
// thread, Re 100, dt = 0.1 h), stepped twice, then B blocks, each of
//   n steps (CPU and wall time, the solver's part timers),
//   n times the transforms of the dim viscous solves and the pressure solve
//   (SeparableSolver::transforms_only: the step's own FFTW plans, so the same
//   kinds, sizes, flags and count per step; in parallel with the transposes),
//   n times the coupling work per step of one body: per component, kernel
//   weights, interpolation of u*, two spreads (multiplier and correction).
// Times are CPU times of the process (the largest over the ranks) unless
// named wall_; every quantity is the minimum over the blocks (the least
// disturbed one on a shared machine); the CPU step/FFT ratio is also given
// per block (min, max).
#include <deal.II/base/utilities.h>

#include <fdas/coupling/kernel_interpolation.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iostream>
#include <malloc.h>
#include <sstream>

#include "../tests/fluid_common.h"

using namespace dealii;
using namespace fdas;

namespace
{
  double
  wall_now()
  {
    return std::chrono::duration<double>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
  }

  double
  cpu_now()
  {
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
  }

  // kB from a line of /proc/self/status ("VmRSS", "VmHWM").
  double
  status_kb(const std::string &key)
  {
    std::ifstream in("/proc/self/status");
    std::string   line;
    while (std::getline(in, line))
      if (line.compare(0, key.size() + 1, key + ":") == 0)
        return std::stod(line.substr(key.size() + 1));
    return 0;
  }

  std::vector<unsigned int>
  parse_grid(const std::string &g)
  {
    std::vector<unsigned int> n;
    std::stringstream         s(g);
    std::string               item;
    while (std::getline(s, item, 'x'))
      n.push_back(std::stoi(item));
    return n;
  }

  // FFTW threads of every solver (the `FFTW threads` parameter).
  unsigned int fftw_threads = 1;

  // Fluid parameter text: box n[0] h x n[1] h (x n[2] h) with h = 1 / n[1].
  template <int dim>
  std::string
  fluid_text(const std::vector<unsigned int> &n, const std::string &kind)
  {
    const double h = 1.0 / n[1];
    std::string  box, zero = (dim == 2 ? "0; 0" : "0; 0; 0"),
                     lid = (dim == 2 ? "1; 0" : "1; 0; 0");
    for (unsigned int a = 0; a < dim; ++a)
      box += (a ? ", " : "") + num(n[a] * h);
    std::string text =
      "subsection Fluid\n set Reynolds number = 100\n"
      " set Time step = " +
      num(0.1 * h) + "\n set Threads = " + std::to_string(fftw_threads) +
      "\n subsection Grid\n  set Box size = " + box +
      "\n  set Cells along x = " + std::to_string(n[0]) + "\n end\n";
    auto face = [&](const std::string &f,
                    const std::string &type,
                    const std::string &velocity) {
      text += " subsection Boundary " + f + "\n  set Type = " + type + "\n";
      if (type == "velocity")
        text += "  set Velocity = " + velocity + "\n";
      text += " end\n";
    };
    const char *axes = "xyz";
    if (kind == "walls") // closed box, lid on y+
      for (unsigned int a = 0; a < dim; ++a)
        for (const char *side : {"-", "+"})
          face(std::string(1, axes[a]) + side,
               "velocity",
               (a == 1 && side[0] == '+') ? lid : zero);
    else if (kind == "channel") // inflow x-, outflow x+, walls across
      {
        face("x-", "velocity", lid);
        face("x+", "outflow", "");
        for (unsigned int a = 1; a < dim; ++a)
          for (const char *side : {"-", "+"})
            face(std::string(1, axes[a]) + side, "velocity", zero);
      }
    else
      AssertThrow(kind == "periodic", ExcMessage("unknown case " + kind));
    return text + "end\n";
  }

  // The paper's bodies as vertex markers (trapezoidal rule, DESIGN.md) at the
  // paper's spacing in grid units: 2D beam 1 x 0.03, 160 x 8 elements on
  // h = 1/256 (Sec. 3.1); 3D plate 1 x 0.03 x 0.25, 84 x 3 x 21 elements on
  // h = 2.8/256 (Sec. 3.2, Fig. 10). Where the body is longer than 0.8 of the
  // box it is cut into bands stacked across (same markers, same work).
  template <int dim>
  void
  paper_body(const Fluid::Grid<dim>      &grid,
             std::vector<Point<dim>>     &X,
             std::vector<double>         &JxW,
             std::array<unsigned int, 3> &count)
  {
    const double          h = grid.h();
    std::array<double, 3> spacing;
    if (dim == 2)
      {
        count   = {{161, 9, 1}};
        spacing = {
          {(1.0 / 160) / (1.0 / 256) * h, (0.03 / 8) / (1.0 / 256) * h, 0}};
      }
    else
      {
        const double hp = 2.8 / 256;
        count           = {{85, 4, 22}};
        spacing         = {
                  {(1.0 / 84) / hp * h, (0.03 / 3) / hp * h, (0.25 / 21) / hp * h}};
      }
    std::array<double, dim> lo, len;
    for (unsigned int a = 0; a < dim; ++a)
      {
        len[a] = grid.length(a);
        lo[a]  = grid.origin()[a];
      }
    const double band      = 0.8 * len[0];
    const double thickness = (count[1] - 1) * spacing[1] + 2 * h;
    X.clear();
    JxW.clear();
    double w = 1;
    for (unsigned int a = 0; a < dim; ++a)
      w *= spacing[a];
    for (unsigned int k = 0; k < count[2]; ++k)
      for (unsigned int j = 0; j < count[1]; ++j)
        for (unsigned int i = 0; i < count[0]; ++i)
          {
            const double s = i * spacing[0];
            const int    b = int(s / band);
            Point<dim>   x;
            x[0] = lo[0] + 0.1 * len[0] + s - b * band;
            x[1] = lo[1] + 0.1 * len[1] + j * spacing[1] + b * thickness;
            if (dim == 3)
              x[dim - 1] = lo[dim - 1] + 0.1 * len[dim - 1] + k * spacing[2];
            for (unsigned int a = 0; a < dim; ++a)
              AssertThrow(x[a] < lo[a] + 0.9 * len[a],
                          ExcMessage("the body does not fit in the box"));
            X.push_back(x);
            JxW.push_back(w);
          }
  }

  template <int dim>
  void
  time_case(const std::vector<unsigned int> &n,
            const std::string               &kind,
            const unsigned int               blocks,
            const double                     seconds)
  {
    const MPI_Comm comm   = MPI_COMM_WORLD;
    const int      n_rank = Utilities::MPI::n_mpi_processes(comm);
    std::size_t    N      = 1;
    for (unsigned int a = 0; a < dim; ++a)
      N *= n[a];

    const double        rss0 = status_kb("VmRSS");
    auto                s    = make_solver<dim>(fluid_text<dim>(n, kind));
    LambdaFunction<dim> u0([](const Point<dim> &x, unsigned int c, double) {
      return 0.5 * std::sin(2 * M_PI * x[(c + 1) % dim]);
    });
    s->set_initial_velocity(u0);
    s->step();
    s->step();
    const double rss1 = status_kb("VmRSS");
    const double mem_vectors =
      Utilities::MPI::sum(double(s->memory_consumption()), comm);
    const double mem_rss = Utilities::MPI::sum(rss1 - rss0, comm) * 1024.0;

    // The body and its per-component interpolators (default kernel).
    std::vector<Point<dim>>     X;
    std::vector<double>         JxW;
    std::array<unsigned int, 3> count;
    paper_body<dim>(s->grid(), X, JxW, count);
    std::array<Coupling::KernelInterpolation<dim>, dim> interp;
    std::string                                         kernel;
    {
      ParameterHandler prm;
      Coupling::KernelInterpolation<dim>::declare_parameters(prm);
      kernel = prm.get("Delta kernel");
      for (auto &I : interp)
        I.parse_parameters(prm);
    }
    std::replace(kernel.begin(), kernel.end(), ' ', '_');
    std::vector<double>                  lambda(X.size(), 1e-3), values, du;
    std::array<std::vector<double>, dim> du_c;
    for (unsigned int c = 0; c < dim; ++c)
      du_c[c].assign(s->velocity(c).size(), 0.0);

    // Steps per block: about seconds / blocks of stepping per block.
    const double t_probe = wall_now();
    s->step();
    const double one_step    = Utilities::MPI::max(wall_now() - t_probe, comm);
    const unsigned int steps = std::max<unsigned int>(
      2, std::min<unsigned int>(200, seconds / blocks / one_step));

    struct Block
    {
      double step, cpu_step, fft, cpu_fft, fft_visc, fft_pres, weights, interp,
        spread, du_pass;
      typename Fluid::NavierStokesSolver<dim>::StepTiming parts;
    };
    std::vector<Block> B(blocks);
    // ms per repetition: CPU time (the largest over the ranks), and wall.
    auto timed = [&](auto &&f, double &cpu, double *wall = nullptr) {
      MPI_Barrier(comm);
      const double w0 = wall_now(), c0 = cpu_now();
      for (unsigned int i = 0; i < steps; ++i)
        f();
      const double c1 = cpu_now();
      MPI_Barrier(comm);
      if (wall)
        *wall = 1e3 * (wall_now() - w0) / steps;
      cpu = 1e3 * Utilities::MPI::max(c1 - c0, comm) / steps;
    };
    for (unsigned int b = 0; b < blocks; ++b)
      {
        Block &k = B[b];
        s->reset_step_timing();
        timed([&] { s->step(); }, k.cpu_step, &k.step);
        k.parts = s->step_timing();
        for (unsigned int c = 0; c <= dim; ++c)
          std::fill(s->separable_solver(c).data(),
                    s->separable_solver(c).data() +
                      s->separable_solver(c).size(),
                    0.0);
        timed(
          [&] {
            for (unsigned int c = 0; c <= dim; ++c)
              s->separable_solver(c).transforms_only();
          },
          k.cpu_fft,
          &k.fft);
        timed(
          [&] {
            for (unsigned int c = 0; c < dim; ++c)
              s->separable_solver(c).transforms_only();
          },
          k.fft_visc);
        timed([&] { s->separable_solver(dim).transforms_only(); }, k.fft_pres);
        timed(
          [&] {
            for (unsigned int c = 0; c < dim; ++c)
              interp[c].reinit(s->lattice(c), X, comm);
          },
          k.weights);
        timed(
          [&] {
            for (unsigned int c = 0; c < dim; ++c)
              interp[c].interpolate(s->velocity(c), values);
          },
          k.interp);
        // Two spreads per step and component: lambda^n into the body force,
        // delta lambda into the correction du.
        timed(
          [&] {
            for (unsigned int c = 0; c < dim; ++c)
              {
                interp[c].spread(lambda, JxW, s->body_force(c));
                interp[c].spread(lambda, JxW, du_c[c]);
              }
          },
          k.spread);
        // RigidBody::correct's full-field pass: a zeroed du per component,
        // added to u (grid-sized, not part of the kernel operations).
        timed(
          [&] {
            for (unsigned int c = 0; c < dim; ++c)
              {
                du.assign(s->velocity(c).size(), 0.0);
                auto &u = s->velocity(c);
                for (std::size_t i = 0; i < u.size(); ++i)
                  u[i] += 1e-300 * du[i];
              }
          },
          k.du_pass);
        s->clear_body_force();
      }
    auto min_of = [&](auto get) {
      double m = get(B[0]);
      for (const Block &k : B)
        m = std::min(m, get(k));
      return m;
    };
    double rmin = 1e300, rmax = 0;
    for (const Block &k : B)
      {
        rmin = std::min(rmin, k.cpu_step / k.cpu_fft);
        rmax = std::max(rmax, k.cpu_step / k.cpu_fft);
      }
    // CPU time of the parts (the machine is shared: CPU time is the less
    // disturbed measure).
    auto part = [&](auto get) {
      return min_of([&](const Block &k) {
        return Utilities::MPI::max(1e3 * get(k.parts) / k.parts.n_steps, comm);
      });
    };
    const double p_expl =
      part([](const auto &p) { return p.explicit_terms.cpu; });
    const double p_visc =
      part([](const auto &p) { return p.viscous_solves.cpu; });
    const double p_pres =
      part([](const auto &p) { return p.pressure_solve.cpu; });
    const double p_proj  = part([](const auto &p) { return p.projection.cpu; });
    const double p_total = part([](const auto &p) { return p.total.cpu; });
    const double step    = min_of([](const Block &k) { return k.step; });
    const double fft     = min_of([](const Block &k) { return k.fft; });
    const double weights = min_of([](const Block &k) { return k.weights; });
    const double intp    = min_of([](const Block &k) { return k.interp; });
    const double spread  = min_of([](const Block &k) { return k.spread; });
    const double du_pass = min_of([](const Block &k) { return k.du_pass; });
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      {
        std::ostringstream g;
        for (unsigned int a = 0; a < dim; ++a)
          g << (a ? "x" : "") << n[a];
        std::cout << std::setprecision(4) << "result: dim=" << dim
                  << " grid=" << g.str() << " case=" << kind
                  << " ranks=" << n_rank << " threads=" << fftw_threads
                  << " N=" << N << " steps_per_block=" << steps
                  << " blocks=" << blocks << " wall_step_ms=" << step
                  << " cpu_step_ms="
                  << min_of([](const Block &k) { return k.cpu_step; })
                  << " parts_total_cpu_ms=" << p_total
                  << " explicit_ms=" << p_expl << " viscous_ms=" << p_visc
                  << " pressure_ms=" << p_pres << " projection_ms=" << p_proj
                  << " other_ms="
                  << std::max(0.0, p_total - p_expl - p_visc - p_pres - p_proj)
                  << " wall_fft_ms=" << fft << " cpu_fft_ms="
                  << min_of([](const Block &k) { return k.cpu_fft; })
                  << " fft_viscous_ms="
                  << min_of([](const Block &k) { return k.fft_visc; })
                  << " fft_pressure_ms="
                  << min_of([](const Block &k) { return k.fft_pres; })
                  << " ratio_min=" << rmin << " ratio_max=" << rmax
                  << " markers=" << X.size() << " body=" << count[0] << "x"
                  << count[1]
                  << (dim == 3 ? "x" + std::to_string(count[2]) : "")
                  << " kernel=" << kernel << " weights_ms=" << weights
                  << " interp_ms=" << intp << " spread_ms=" << spread
                  << " du_pass_ms=" << du_pass
                  << " mem_vectors_bytes=" << mem_vectors
                  << " mem_rss_bytes=" << mem_rss
                  << " rss_before_kb=" << long(rss0)
                  << " rss_after_kb=" << long(rss1) << std::endl;
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // Large blocks always from mmap (no dynamic threshold), so that every
  // solver's memory returns to the system when it is freed and the VmRSS
  // difference of the next grid counts only its own memory.
  // (After MPI_Init: Open MPI may switch mmap off.)
  mallopt(M_MMAP_MAX, 1 << 20);
  mallopt(M_MMAP_THRESHOLD, 64 * 1024);
  mallopt(M_TRIM_THRESHOLD, 128 * 1024);
  std::string  grids   = "128x128,256x256,512x512,1024x1024,2048x512,"
                         "32x32x32,64x64x64,96x96x96,128x128x128";
  std::string  cases   = "periodic,walls";
  unsigned int blocks  = 5;
  double       seconds = 5;
  for (int i = 1; i + 1 < argc; i += 2)
    {
      const std::string key = argv[i], value = argv[i + 1];
      if (key == "--grids")
        grids = value;
      else if (key == "--cases")
        cases = value;
      else if (key == "--blocks")
        blocks = std::stoi(value);
      else if (key == "--seconds")
        seconds = std::stod(value);
      else if (key == "--fftw-threads")
        fftw_threads = std::stoi(value);
      else
        {
          std::cerr << "unknown option " << key << std::endl;
          return 1;
        }
    }
  std::stringstream gs(grids);
  std::string       g;
  while (std::getline(gs, g, ','))
    {
      std::stringstream cs(cases);
      std::string       kind;
      const auto        n = parse_grid(g);
      while (std::getline(cs, kind, ','))
        if (n.size() == 2)
          time_case<2>(n, kind, blocks, seconds);
        else
          time_case<3>(n, kind, blocks, seconds);
    }
  return 0;
}
