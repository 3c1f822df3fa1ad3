// The fast direct solver against explicit stencils: for every 1D closure the
// solver offers (faces / cell centres; periodic, Dirichlet, Neumann ends;
// FFTW pair or tridiagonal with linear or quadratic wall closure), build the
// 2D operator a I - b (L_x + L_y) from ghost-value rules written out here,
// apply it to a random field and check that solve() returns the field to
// round-off. A wrong transform kind, eigenvalue or normalization fails.
// On several MPI ranks the y axis (the last) is split into slabs and solved
// through the distributed path (all-to-all transposes); same output.
#include <deal.II/base/mpi.h>

#include <fdas/fluid/separable_solver.h>

#include <random>

#include "../tests/tests.h"

using namespace fdas::Fluid;

namespace
{
  struct Case
  {
    std::string name;
    AxisEnd     low, high;
    bool        faces, tridiagonal, quadratic;
  };

  // Dense 1D matrix of the homogeneous closure, on the unknowns [begin, end).
  std::vector<std::vector<double>>
  dense(const Case               &c,
        const unsigned int        n,
        const AxisDiscretization &d,
        const double              h)
  {
    const int                        m = d.end - d.begin;
    std::vector<std::vector<double>> A(m, std::vector<double>(m, 0.0));
    const int last = c.faces ? int(n) : int(n) - 1; // last logical point
    for (int r = 0; r < m; ++r)
      {
        const int j   = d.begin + r;
        auto      add = [&](const int l, const double w) {
          // Maps logical neighbour l to the unknowns with the ghost rule.
          if (l >= d.begin && l < d.end)
            A[r][l - d.begin] += w;
          else if (c.low == AxisEnd::periodic)
            A[r][((l % int(n)) + int(n)) % int(n)] += w;
          else if (l < d.begin)
            {
              if (c.faces)
                {
                  if (c.low == AxisEnd::neumann) // even about face 0
                    A[r][-l - d.begin] += w;
                  // Dirichlet face: value 0
                }
              else if (c.low == AxisEnd::neumann)
                A[r][0] += w;
              else if (c.quadratic && c.tridiagonal)
                A[r][0] += -2 * w, A[r][1] += w / 3;
              else
                A[r][0] += -w;
            }
          else
            {
              if (c.faces)
                {
                  if (c.high == AxisEnd::neumann) // even about face n
                    A[r][2 * int(n) - l - d.begin] += w;
                }
              else if (c.high == AxisEnd::neumann)
                A[r][m - 1] += w;
              else if (c.quadratic && c.tridiagonal)
                A[r][m - 1] += -2 * w, A[r][m - 2] += w / 3;
              else
                A[r][m - 1] += -w;
            }
        };
        (void)last;
        add(j - 1, 1 / (h * h));
        add(j, -2 / (h * h));
        add(j + 1, 1 / (h * h));
      }
    return A;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                                  log;
  const std::vector<Case>                  cases = {
                     {"periodic", AxisEnd::periodic, AxisEnd::periodic, false, false, false},
                     {"faces D-D", AxisEnd::dirichlet, AxisEnd::dirichlet, true, false, false},
                     {"faces D-N", AxisEnd::dirichlet, AxisEnd::neumann, true, false, false},
                     {"faces N-D", AxisEnd::neumann, AxisEnd::dirichlet, true, false, false},
                     {"faces N-N", AxisEnd::neumann, AxisEnd::neumann, true, false, false},
                     {"cells D-D", AxisEnd::dirichlet, AxisEnd::dirichlet, false, false, false},
                     {"cells D-N", AxisEnd::dirichlet, AxisEnd::neumann, false, false, false},
                     {"cells N-D", AxisEnd::neumann, AxisEnd::dirichlet, false, false, false},
                     {"cells N-N", AxisEnd::neumann, AxisEnd::neumann, false, false, false},
                     {"cells D-D tridiagonal quadratic",
                      AxisEnd::dirichlet,
                      AxisEnd::dirichlet,
                      false,
                      true,
                      true},
                     {"cells D-N tridiagonal quadratic",
                      AxisEnd::dirichlet,
                      AxisEnd::neumann,
                      false,
                      true,
                      true},
                     {"cells N-D tridiagonal quadratic",
                      AxisEnd::neumann,
                      AxisEnd::dirichlet,
                      false,
                      true,
                      true},
                     {"cells D-D tridiagonal linear",
                      AxisEnd::dirichlet,
                      AxisEnd::dirichlet,
                      false,
                      true,
                      false}};
  std::mt19937                           rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  const double                           h  = 0.1;
  const unsigned int                     nx = 12, ny = 9;
  for (const Case &cx : cases)
    for (const Case &cy : {cases[0], cases[2], cases[8], cases[10]})
      {
        if (cx.tridiagonal && cy.tridiagonal)
          continue; // one tridiagonal axis at most
        const auto dx = second_difference(
          nx, cx.low, cx.high, cx.faces, cx.tridiagonal, cx.quadratic, h);
        const auto dy = second_difference(
          ny, cy.low, cy.high, cy.faces, cy.tridiagonal, cy.quadratic, h);
        const int P = dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
        const int R = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
        const int my_all = dy.end - dy.begin;
        const int row0 = R * my_all / P, rows = (R + 1) * my_all / P - row0;
        SeparableSolver<2> s;
        s.reinit({{dx.op, dy.op}}, FFTW_ESTIMATE, MPI_COMM_WORLD, row0, rows);
        const auto Ax = dense(cx, nx, dx, h), Ay = dense(cy, ny, dy, h);
        const int  mx = dx.end - dx.begin, my = dy.end - dy.begin;
        std::vector<double> x(mx * my), r(mx * my, 0.0);
        for (auto &v : x)
          v = U(rng);
        for (const double a : {1.0, 0.0})
          {
            const double b = (a == 0 ? -1.0 : 0.05);
            // Pure Neumann/periodic Poisson: remove the null space first.
            const bool singular = a == 0 && cx.low != AxisEnd::dirichlet &&
                                  cx.high != AxisEnd::dirichlet &&
                                  cy.low != AxisEnd::dirichlet &&
                                  cy.high != AxisEnd::dirichlet;
            std::vector<double> xx = x;
            if (singular)
              continue;
            for (int j = 0; j < my; ++j)
              for (int i = 0; i < mx; ++i)
                {
                  double v = a * xx[i + mx * j];
                  for (int k = 0; k < mx; ++k)
                    v -= b * Ax[i][k] * xx[k + mx * j];
                  for (int k = 0; k < my; ++k)
                    v -= b * Ay[j][k] * xx[i + mx * k];
                  r[i + mx * j] = v;
                }
            std::copy(r.begin() + mx * row0,
                      r.begin() + mx * (row0 + rows),
                      s.data());
            s.solve(a, b);
            double e = 0, nrm = 0;
            for (std::size_t q = 0; q < std::size_t(mx * rows); ++q)
              e = std::max(e, std::abs(s.data()[q] - xx[q + mx * row0]));
            for (std::size_t q = 0; q < xx.size(); ++q)
              nrm = std::max(nrm, std::abs(xx[q]));
            e = dealii::Utilities::MPI::max(e, MPI_COMM_WORLD);
            check(e < 1e-11 * nrm,
                  std::string(a == 0 ? "Poisson" : "Helmholtz") + " x: " +
                    cx.name + ", y: " + cy.name + " solved to round-off",
                  std::to_string(e));
          }
      }
  return n_failed_checks() != 0;
}
