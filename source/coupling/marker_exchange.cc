#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <fdas/coupling/marker_exchange.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <utility>

namespace fdas
{
  namespace Coupling
  {
    namespace
    {
      // Message tags of the per-call exchanges (reinit() uses collectives).
      constexpr int tag_interpolate = 4201;
      constexpr int tag_spread      = 4202;

      double
      seconds_since(const std::chrono::steady_clock::time_point &start)
      {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                             start)
          .count();
      }

      /**
       * The lattice of the differences (u[l + e_d] - u[l]) / h of @p L: the
       * midpoints, h/2 further along d, with the storage (strides, ghosts) of
       * @p L, so that midpoint l has the storage index of point l. On a
       * non-periodic axis there is one midpoint fewer than points, also in
       * the ghost layer (the last one lies between the last two stored points).
       */
      template <int dim>
      Fluid::Lattice<dim>
      midpoint_lattice(const Fluid::Lattice<dim> &L, const unsigned int d)
      {
        Fluid::Lattice<dim> S = L;
        S.first_point[d] += 0.5 * L.h;
        if (L.period[d] == 0)
          {
            if (S.owned_end[d] == int(L.n_global[d] + L.n_ghost))
              --S.owned_end[d];
            --S.n_global[d];
          }
        return S;
      }
    } // namespace


    template <int dim>
    void
    MarkerExchange<dim>::select_kernel(const std::string &name,
                                       const std::string &path)
    {
      // One weight table per lattice; each KernelInterpolation owns a kernel.
      std::vector<KernelInterpolation<dim>> k(dim + 1 + dim * dim);
      for (auto &i : k)
        i.select_kernel(name, path);
      interp  = std::move(k);
      n_slots = 0;
    }


    template <int dim>
    const DeltaKernel<dim> &
    MarkerExchange<dim>::kernel() const
    {
      AssertThrow(!interp.empty(),
                  dealii::ExcMessage("MarkerExchange: no kernel selected"));
      return interp[0].kernel();
    }


    template <int dim>
    void
    MarkerExchange<dim>::reinit(
      const Fluid::NavierStokesSolver<dim>  &fluid,
      const std::vector<dealii::Point<dim>> &positions,
      const bool                             with_derivatives)
    {
      const auto start = std::chrono::steady_clock::now();
      AssertThrow(!interp.empty(),
                  dealii::ExcMessage("MarkerExchange: no kernel selected"));
      mpi_comm  = fluid.communicator();
      n_ranks   = dealii::Utilities::MPI::n_mpi_processes(mpi_comm);
      this_rank = dealii::Utilities::MPI::this_mpi_process(mpi_comm);
      n_local   = positions.size();

      n_slots = with_derivatives ? dim + 1 + dim * dim : dim;
      lattices.resize(n_slots);
      for (unsigned int c = 0; c < dim; ++c)
        lattices[slot(c)] = fluid.lattice(c);
      if (with_derivatives)
        {
          lattices[slot(dim)] = fluid.lattice(dim);
          for (unsigned int c = 0; c < dim; ++c)
            for (unsigned int d = 0; d < dim; ++d)
              lattices[slot(c, d)] = midpoint_lattice(lattices[slot(c)], d);
        }

      // The owner checks its markers against every lattice (ghosts included);
      // receivers then never throw.
      std::string outside;
      for (std::size_t m = 0; m < n_local && outside.empty(); ++m)
        for (unsigned int s = 0; s < n_slots && outside.empty(); ++s)
          if (!interp[s].support_inside(lattices[s], positions[m]))
            outside = interp[s].outside_message(lattices[s], positions[m], m);

      if (n_ranks == 1)
        {
          // Direct path: all markers are local, nothing is exchanged.
          if (!outside.empty())
            n_slots = 0; // nothing usable until the next reinit()
          AssertThrow(outside.empty(), dealii::ExcMessage(outside));
          for (unsigned int s = 0; s < n_slots; ++s)
            interp[s].reinit(lattices[s],
                             positions,
                             MPI_COMM_SELF,
                             fluid.threads());
          n_recv = n_local;
          n_sent = 0;
          send_index.clear();
          send_links.clear();
          recv_links.clear();
          times.reinit += seconds_since(start);
          ++times.n_reinit;
          return;
        }

      // One collective gives every rank the slabs and whether anyone failed,
      // so that all ranks throw (with the first failing rank's message) or
      // none does.
      const auto      &grid    = fluid.grid();
      const int        mine[3] = {int(grid.slab_begin()),
                                  int(grid.slab_end()),
                           outside.empty() ? 0 : 1};
      std::vector<int> slabs(3 * n_ranks);
      MPI_Allgather(mine, 3, MPI_INT, slabs.data(), 3, MPI_INT, mpi_comm);
      for (int r = 0; r < n_ranks; ++r)
        if (slabs[3 * r + 2] != 0)
          {
            outside = dealii::Utilities::MPI::broadcast(mpi_comm, outside, r);
            n_slots = 0;
            AssertThrow(false, dealii::ExcMessage(outside));
          }

      // Owner of logical index l along the last axis: the rank whose slab
      // holds it; the ghost layers beyond the walls belong to the end slabs
      // (as Grid::lattice() assigns them). Empty slabs own nothing.
      std::vector<std::pair<int, int>> starts;
      for (int r = 0; r < n_ranks; ++r)
        if (slabs[3 * r] < slabs[3 * r + 1])
          starts.emplace_back(slabs[3 * r], r);
      std::sort(starts.begin(), starts.end());
      const auto owner = [&starts](const int l) {
        const auto it = std::upper_bound(starts.begin(),
                                         starts.end(),
                                         std::make_pair(l, INT_MAX));
        return it == starts.begin() ? starts.front().second :
                                      std::prev(it)->second;
      };

      // Lattices that differ along the last axis (the support there decides
      // the destinations): at most four distinct first points.
      constexpr unsigned int    last = dim - 1;
      std::vector<unsigned int> axis_slots;
      for (unsigned int s = 0; s < n_slots; ++s)
        if (std::none_of(axis_slots.begin(),
                         axis_slots.end(),
                         [&](const unsigned int t) {
                           return lattices[t].first_point[last] ==
                                  lattices[s].first_point[last];
                         }))
          axis_slots.push_back(s);

      const unsigned int width = kernel().support();
      std::vector<int>   send_count(n_ranks, 0), recv_count(n_ranks, 0);
      std::vector<std::pair<int, std::size_t>> copies; // (rank, marker)
      copies.reserve(n_local + n_local / 4);
      std::vector<int> dest;
      for (std::size_t m = 0; m < n_local; ++m)
        {
          dest.clear();
          for (const unsigned int s : axis_slots)
            {
              const Fluid::Lattice<dim> &L = lattices[s];
              const int                  base =
                interp[s].support_begin(L, positions[m][last], last);
              for (unsigned int j = 0; j < width; ++j)
                {
                  int l = base + int(j);
                  if (L.period[last] > 0)
                    l = ((l % int(L.period[last])) + int(L.period[last])) %
                        int(L.period[last]);
                  dest.push_back(owner(l));
                }
            }
          std::sort(dest.begin(), dest.end());
          dest.erase(std::unique(dest.begin(), dest.end()), dest.end());
          for (const int r : dest)
            {
              copies.emplace_back(r, m);
              ++send_count[r];
            }
        }
      MPI_Alltoall(
        send_count.data(), 1, MPI_INT, recv_count.data(), 1, MPI_INT, mpi_comm);

      // Blocks per rank, ascending (a stable counting sort keeps the markers'
      // order inside a block).
      std::vector<int> send_begin(n_ranks + 1, 0), recv_begin(n_ranks + 1, 0);
      for (int r = 0; r < n_ranks; ++r)
        {
          send_begin[r + 1] = send_begin[r] + send_count[r];
          recv_begin[r + 1] = recv_begin[r] + recv_count[r];
        }
      AssertThrow(std::size_t(send_begin[n_ranks]) * dim < INT_MAX &&
                    std::size_t(recv_begin[n_ranks]) * dim < INT_MAX,
                  dealii::ExcMessage("MarkerExchange: too many markers"));
      send_index.resize(copies.size());
      {
        std::vector<int> next(send_begin.begin(), send_begin.end() - 1);
        for (const auto &[r, m] : copies)
          send_index[next[r]++] = m;
      }
      send_links.clear();
      recv_links.clear();
      for (int r = 0; r < n_ranks; ++r)
        {
          if (send_count[r] > 0)
            send_links.push_back(
              {r, std::size_t(send_begin[r]), std::size_t(send_begin[r + 1])});
          if (recv_count[r] > 0)
            recv_links.push_back(
              {r, std::size_t(recv_begin[r]), std::size_t(recv_begin[r + 1])});
        }
      n_sent = copies.size() - send_count[this_rank];
      n_recv = recv_begin[n_ranks];

      // The positions, dim doubles per copy.
      std::vector<double> sendbuf(copies.size() * dim), recvbuf(n_recv * dim);
      for (std::size_t i = 0; i < send_index.size(); ++i)
        for (unsigned int a = 0; a < dim; ++a)
          sendbuf[i * dim + a] = positions[send_index[i]][a];
      std::vector<int> scount(n_ranks), sdispl(n_ranks), rcount(n_ranks),
        rdispl(n_ranks);
      for (int r = 0; r < n_ranks; ++r)
        {
          scount[r] = send_count[r] * dim, sdispl[r] = send_begin[r] * dim;
          rcount[r] = recv_count[r] * dim, rdispl[r] = recv_begin[r] * dim;
        }
      MPI_Alltoallv(sendbuf.data(),
                    scount.data(),
                    sdispl.data(),
                    MPI_DOUBLE,
                    recvbuf.data(),
                    rcount.data(),
                    rdispl.data(),
                    MPI_DOUBLE,
                    mpi_comm);
      std::vector<dealii::Point<dim>> received(n_recv);
      for (std::size_t i = 0; i < n_recv; ++i)
        for (unsigned int a = 0; a < dim; ++a)
          received[i][a] = recvbuf[i * dim + a];

      // Weights of the points this rank owns (zero elsewhere).
      for (unsigned int s = 0; s < n_slots; ++s)
        interp[s].reinit(lattices[s], received, MPI_COMM_SELF);
      times.reinit += seconds_since(start);
      ++times.n_reinit;
    }


    template <int dim>
    void
    MarkerExchange<dim>::check_slot(const unsigned int         s,
                                    const std::vector<double> &field) const
    {
      AssertThrow(s < n_slots,
                  dealii::ExcMessage(
                    s < dim ? "MarkerExchange: call reinit() first" :
                              "MarkerExchange: the pressure and the velocity "
                              "derivatives need reinit() with_derivatives"));
      AssertThrow(field.size() == lattices[s].size(),
                  dealii::ExcMessage(
                    "MarkerExchange: the field does not match the lattice"));
    }


    template <int dim>
    void
    MarkerExchange<dim>::interpolate_slots(
      const std::vector<unsigned int>                &slots,
      const std::vector<const std::vector<double> *> &fields,
      const std::vector<std::vector<double> *>       &values) const
    {
      const auto         start = std::chrono::steady_clock::now();
      const unsigned int K     = slots.size();
      for (unsigned int j = 0; j < K; ++j)
        check_slot(slots[j], *fields[j]);
      // The slots past the pressure are the differences along d.
      const auto local =
        [&](const unsigned int j, double *out, const unsigned int stride) {
          const unsigned int s = slots[j];
          if (s <= dim)
            interp[s].interpolate_local(*fields[j], out, stride);
          else
            interp[s].interpolate_local(*fields[j],
                                        out,
                                        stride,
                                        lattices[s].stride[(s - dim - 1) % dim],
                                        1.0 / lattices[s].h);
        };

      if (n_ranks == 1)
        {
          // Direct path: straight into the results.
          for (unsigned int j = 0; j < K; ++j)
            {
              values[j]->resize(n_local);
              local(j, values[j]->data(), 1);
            }
          times.interpolation += seconds_since(start);
          ++times.n_interpolation;
          return;
        }

      // Partial sums of the received markers (K per marker), sent back to the
      // markers' owners.
      slab_side.resize(n_recv * K);
      for (unsigned int j = 0; j < K; ++j)
        local(j, slab_side.data() + j, K);
      owner_side.resize(send_index.size() * K);
      transfer(recv_links,
               slab_side.data(),
               send_links,
               owner_side.data(),
               K,
               tag_interpolate);

      // Sum the parts in ascending rank order (deterministic).
      for (unsigned int j = 0; j < K; ++j)
        values[j]->assign(n_local, 0.0);
      for (std::size_t i = 0; i < send_index.size(); ++i)
        for (unsigned int j = 0; j < K; ++j)
          (*values[j])[send_index[i]] += owner_side[i * K + j];
      times.interpolation += seconds_since(start);
      ++times.n_interpolation;
    }


    template <int dim>
    void
    MarkerExchange<dim>::transfer(const std::vector<Link> &from,
                                  const double            *source,
                                  const std::vector<Link> &to,
                                  double                  *destination,
                                  const unsigned int       K,
                                  const int                tag) const
    {
      // The blocks of the partner ranks by point-to-point messages; this
      // rank's own block (the same markers in the same order) by a copy.
      requests.clear();
      const Link *self = nullptr;
      for (const Link &l : from)
        if (l.rank == this_rank)
          self = &l;
        else
          {
            requests.emplace_back();
            MPI_Isend(source + l.begin * K,
                      int((l.end - l.begin) * K),
                      MPI_DOUBLE,
                      l.rank,
                      tag,
                      mpi_comm,
                      &requests.back());
          }
      for (const Link &l : to)
        if (l.rank == this_rank)
          std::copy(source + self->begin * K,
                    source + self->end * K,
                    destination + l.begin * K);
        else
          {
            requests.emplace_back();
            MPI_Irecv(destination + l.begin * K,
                      int((l.end - l.begin) * K),
                      MPI_DOUBLE,
                      l.rank,
                      tag,
                      mpi_comm,
                      &requests.back());
          }
      MPI_Waitall(int(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
    }


    template <int dim>
    void
    MarkerExchange<dim>::spread_slots(
      const std::vector<unsigned int>                &slots,
      const std::vector<const std::vector<double> *> &values,
      const std::vector<double>                      &JxW,
      const std::vector<std::vector<double> *>       &fields) const
    {
      const auto         start = std::chrono::steady_clock::now();
      const unsigned int K     = slots.size();
      AssertThrow(JxW.size() == n_local,
                  dealii::ExcMessage(
                    "MarkerExchange::spread: JxW needs one entry per marker"));
      for (unsigned int j = 0; j < K; ++j)
        {
          check_slot(slots[j], *fields[j]);
          AssertThrow(values[j]->size() == n_local,
                      dealii::ExcMessage("MarkerExchange::spread: values need "
                                         "one entry per marker"));
        }

      if (n_ranks == 1)
        {
          for (unsigned int j = 0; j < K; ++j)
            interp[slots[j]].spread(*values[j], JxW, *fields[j]);
          times.spreading += seconds_since(start);
          ++times.n_spreading;
          return;
        }

      // values * JxW to every slab the marker's support touches.
      owner_side.resize(send_index.size() * K);
      for (std::size_t i = 0; i < send_index.size(); ++i)
        for (unsigned int j = 0; j < K; ++j)
          owner_side[i * K + j] =
            (*values[j])[send_index[i]] * JxW[send_index[i]];
      slab_side.resize(n_recv * K);
      transfer(send_links,
               owner_side.data(),
               recv_links,
               slab_side.data(),
               K,
               tag_spread);
      for (unsigned int j = 0; j < K; ++j)
        interp[slots[j]].spread_local(slab_side.data() + j, K, *fields[j]);
      times.spreading += seconds_since(start);
      ++times.n_spreading;
    }


    template <int dim>
    void
    MarkerExchange<dim>::interpolate(const unsigned int         c,
                                     const std::vector<double> &field,
                                     std::vector<double>       &values) const
    {
      AssertThrow(c <= dim, dealii::ExcMessage("component out of range"));
      interpolate_slots({slot(c)}, {&field}, {&values});
    }


    template <int dim>
    void
    MarkerExchange<dim>::interpolate_derivative(
      const unsigned int         c,
      const unsigned int         d,
      const std::vector<double> &field,
      std::vector<double>       &values) const
    {
      AssertThrow(c < dim && d < dim,
                  dealii::ExcMessage("component or axis out of range"));
      interpolate_slots({slot(c, d)}, {&field}, {&values});
    }


    template <int dim>
    void
    MarkerExchange<dim>::interpolate_vector(
      const std::array<const std::vector<double> *, dim> &fields,
      std::array<std::vector<double>, dim>               &values) const
    {
      std::vector<unsigned int>                slots(dim);
      std::vector<const std::vector<double> *> f(dim);
      std::vector<std::vector<double> *>       v(dim);
      for (unsigned int c = 0; c < dim; ++c)
        slots[c] = slot(c), f[c] = fields[c], v[c] = &values[c];
      interpolate_slots(slots, f, v);
    }


    template <int dim>
    void
    MarkerExchange<dim>::interpolate_gradient(
      const std::array<const std::vector<double> *, dim>    &fields,
      std::array<std::array<std::vector<double>, dim>, dim> &gradient) const
    {
      std::vector<unsigned int>                slots;
      std::vector<const std::vector<double> *> f;
      std::vector<std::vector<double> *>       v;
      for (unsigned int c = 0; c < dim; ++c)
        for (unsigned int d = 0; d < dim; ++d)
          {
            slots.push_back(slot(c, d));
            f.push_back(fields[c]);
            v.push_back(&gradient[c][d]);
          }
      interpolate_slots(slots, f, v);
    }


    template <int dim>
    void
    MarkerExchange<dim>::spread(const unsigned int         c,
                                const std::vector<double> &values,
                                const std::vector<double> &JxW,
                                std::vector<double>       &field) const
    {
      AssertThrow(c <= dim, dealii::ExcMessage("component out of range"));
      spread_slots({slot(c)}, {&values}, JxW, {&field});
    }


    template <int dim>
    void
    MarkerExchange<dim>::spread_vector(
      const std::array<const std::vector<double> *, dim> &values,
      const std::vector<double>                          &JxW,
      const std::array<std::vector<double> *, dim>       &fields) const
    {
      std::vector<unsigned int>                slots(dim);
      std::vector<const std::vector<double> *> v(dim);
      std::vector<std::vector<double> *>       f(dim);
      for (unsigned int c = 0; c < dim; ++c)
        slots[c] = slot(c), v[c] = values[c], f[c] = fields[c];
      spread_slots(slots, v, JxW, f);
    }


    template class MarkerExchange<2>;
    template class MarkerExchange<3>;
  } // namespace Coupling
} // namespace fdas
