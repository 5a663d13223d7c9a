#pragma once
// hydro::Exchange over MPI (docs/parallel.md, "Decomposed continuum"): the processes of a
// communicator as a periodic 2-D process grid over the horizontal plane of a continuum
// grid, each computing one block of columns (hydro/partition.hpp). Only programs that use
// MPI include this header; the rest of the library knows nothing of MPI.
//
//   auto x = std::make_shared<shaken::mpi::CartesianExchange>(
//       MPI_COMM_WORLD, shaken::hydro::horizontal_counts(solver.grid()), solver.grid().nz());
//   solver.decompose(x);  // every rank, on the same whole state
//
// The ghost columns are exchanged along x first and then along y with the x ghosts
// included, so that the corner columns arrive too. Every call is made from one thread (the
// caller's), so MPI_THREAD_FUNNELED is enough.

#include <mpi.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "shaken/core/error.hpp"
#include "shaken/hydro/partition.hpp"

namespace shaken::mpi {

class CartesianExchange final : public hydro::Exchange {
 public:
  static constexpr int ghosts = max_depth;  ///< the deepest halo (hydro/partition.hpp)

  /// The processes of `comm` over a grid of counts (nx, ny) columns of nz points; dims is
  /// the process grid (px, py), {0, 0} for MPI_Dims_create's. InvalidParameter if a block
  /// would be narrower than `ghosts` along a divided axis.
  CartesianExchange(MPI_Comm comm, std::array<int, 2> counts, int nz, std::array<int, 2> dims = {0, 0})
      : counts_(counts), nz_(nz) {
    int size = 1;
    MPI_Comm_size(comm, &size);
    dims_ = process_grid(size, counts, dims);
    const int periods[2] = {1, 1};
    MPI_Cart_create(comm, 2, dims_.data(), periods, 0, &cart_);
    MPI_Comm_rank(cart_, &rank_);
    blocks_.resize(static_cast<std::size_t>(size));
    columns_.resize(static_cast<std::size_t>(size));
    for (int r = 0; r < size; ++r) {
      std::array<int, 2> c{};
      MPI_Cart_coords(cart_, r, 2, c.data());
      blocks_[r] = hydro::block_of(counts_, dims_, c);
      columns_[r] = hydro::columns_around(counts_, blocks_[r], 0);
    }
    for (int a = 0; a < 2; ++a) MPI_Cart_shift(cart_, a, 1, &low_[a], &high_[a]);
    // the slabs of every exchange, and its buffers at their largest (ReferenceEngine::step's
    // 11 arrays at depth 2), so that no exchange allocates: one may run inside a thread
    // team, which must not throw
    std::size_t largest = 0;
    for (int a = 0; a < 2; ++a)
      for (int d = 1; d <= ghosts; ++d) {
        slabs_[a][d - 1] = slabs(a, d);
        largest = std::max(largest, slabs_[a][d - 1][0].size());
      }
    for (auto& buf : buffers_) buf.reserve(11 * largest * static_cast<std::size_t>(nz_));
    pending_arrays_.reserve(32);  // more than any engine exchanges at once
  }
  ~CartesianExchange() override { MPI_Comm_free(&cart_); }
  CartesianExchange(const CartesianExchange&) = delete;
  CartesianExchange& operator=(const CartesianExchange&) = delete;

  std::array<int, 2> counts() const noexcept override { return counts_; }
  int nz() const noexcept override { return nz_; }
  hydro::Block block() const noexcept override { return blocks_[static_cast<std::size_t>(rank_)]; }
  std::array<int, 2> dims() const noexcept { return dims_; }

  /// The process grid of `size` processes over counts (nx, ny) columns: dims as given, its
  /// zeros filled by MPI_Dims_create (local, not collective), or that grid transposed if
  /// only the transpose divides the columns (none given); InvalidParameter if a block would
  /// be narrower than `ghosts` along a divided axis.
  static std::array<int, 2> process_grid(int size, std::array<int, 2> counts, std::array<int, 2> dims = {0, 0}) {
    const bool chosen = dims[0] == 0 && dims[1] == 0;
    for (int a = 0; a < 2; ++a)
      if (counts[a] == 1) dims[a] = 1;
    MPI_Dims_create(size, 2, dims.data());
    const auto fits = [&](std::array<int, 2> d) {
      for (int a = 0; a < 2; ++a)
        if (d[a] > 1 && counts[a] / d[a] < ghosts) return false;
      return true;
    };
    if (chosen && !fits(dims) && fits({dims[1], dims[0]})) std::swap(dims[0], dims[1]);
    for (int a = 0; a < 2; ++a)
      if (dims[a] > 1 && counts[a] / dims[a] < ghosts)
        throw InvalidParameter("mpirun -np", std::to_string(size),
                               "a process grid whose blocks are at least " + std::to_string(ghosts) +
                                   " columns wide (here " + std::to_string(counts[0]) + " x " +
                                   std::to_string(counts[1]) + " columns over " + std::to_string(dims[0]) +
                                   " x " + std::to_string(dims[1]) + " processes: fewer ranks or more columns)");
    return dims;
  }

  void halo(std::span<double* const> arrays, int depth) override {
    halo_begin(arrays, depth);
    halo_end();
  }
  /// Posts the exchange along the first divided axis; halo_end waits for it and does the
  /// second (which carries the first's ghosts for the corners, so it cannot start earlier).
  void halo_begin(std::span<double* const> arrays, int depth) override {
    if (pending_axis_ >= 0)  // its requests would be overwritten
      throw std::logic_error("shaken::mpi: halo_begin while another exchange is pending");
    pending_arrays_.assign(arrays.begin(), arrays.end());
    pending_depth_ = depth;
    pending_axis_ = -1;
    if (arrays.empty()) return;
    for (int a = 0; a < 2 && pending_axis_ < 0; ++a)
      if (dims_[a] > 1) {
        post_along(a, arrays, depth);
        pending_axis_ = a;
      }
  }
  void halo_end() override {
    if (pending_axis_ < 0) return;
    const std::span<double* const> arrays(pending_arrays_);
    finish_along(pending_axis_, arrays, pending_depth_);
    for (int a = pending_axis_ + 1; a < 2; ++a)
      if (dims_[a] > 1) {
        post_along(a, arrays, pending_depth_);
        finish_along(a, arrays, pending_depth_);
      }
    pending_axis_ = -1;
  }

  void share_columns(std::span<double* const> arrays, std::size_t per_column) override {
    const std::size_t size = columns_.size();
    if (size == 1 || arrays.empty()) return;
    std::vector<int> count(size), offset(size);
    std::size_t total = 0;
    for (std::size_t r = 0; r < size; ++r) {
      const std::size_t n = columns_[r].size() * per_column * arrays.size();
      count[r] = static_cast<int>(n);
      offset[r] = static_cast<int>(total);
      total += n;
    }
    if (total > static_cast<std::size_t>(std::numeric_limits<int>::max()))  // MPI's int counts
      throw InvalidParameter("gathered values", std::to_string(total),
                             "at most " + std::to_string(std::numeric_limits<int>::max()) + " per call");
    recv_.resize(total);
    // this process's part straight into its place in the gathered buffer
    double* mine = recv_.data() + offset[static_cast<std::size_t>(rank_)];
    copy_columns(arrays, columns_[static_cast<std::size_t>(rank_)], per_column, mine, true);
    MPI_Request r;
    MPI_Iallgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, recv_.data(), count.data(), offset.data(),
                    MPI_DOUBLE, cart_, &r);
    complete(&r, 1);
    for (std::size_t r = 0; r < size; ++r)
      if (static_cast<int>(r) != rank_)
        copy_columns(arrays, columns_[r], per_column, recv_.data() + offset[r], false);
  }

  void max(std::span<double> x) override {
    reduce(x.data(), static_cast<int>(x.size()), MPI_DOUBLE, MPI_MAX);
  }
  void min(std::span<std::uint64_t> x) override {
    reduce(x.data(), static_cast<int>(x.size()), MPI_UINT64_T, MPI_MIN);
  }
  void sum(std::span<std::uint64_t> x) override {
    reduce(x.data(), static_cast<int>(x.size()), MPI_UINT64_T, MPI_SUM);
  }
  bool any(bool b) override {
    int v = b ? 1 : 0;
    reduce(&v, 1, MPI_INT, MPI_LOR);
    return v != 0;
  }

 private:
  /// Waits for n requests: polls for 100 µs, then sleeps 20 µs between polls. A
  /// blocking MPI wait spins on its core for as long as it waits, which on a shared or
  /// oversubscribed host (a busy process beside, more ranks than cores) takes the core
  /// from the rank being waited for, as spinning thread barriers did (docs/hydro.md,
  /// "Threads"); a wait that sleeps gives it back. On idle cores most exchanges of a step
  /// complete within the polls (bench/RESULTS.md: what the sleeps cost there).
  static void complete(MPI_Request* r, int n) {
    int done = 0;
    const auto spin_until = std::chrono::steady_clock::now() + std::chrono::microseconds(100);
    do {
      MPI_Testall(n, r, &done, MPI_STATUSES_IGNORE);
      if (done) return;
    } while (std::chrono::steady_clock::now() < spin_until);
    for (;;) {
      MPI_Testall(n, r, &done, MPI_STATUSES_IGNORE);
      if (done) return;
      std::this_thread::sleep_for(std::chrono::microseconds(20));
    }
  }
  /// An all-reduce in place, waited for by complete().
  void reduce(void* x, int n, MPI_Datatype type, MPI_Op op) {
    MPI_Request r;
    MPI_Iallreduce(MPI_IN_PLACE, x, n, type, op, cart_, &r);
    complete(&r, 1);
  }

  /// Packs (to_buffer) or unpacks the given columns of every array, array by array, each
  /// column's `per_column` values (at column × per_column) in turn.
  static void copy_columns(std::span<double* const> arrays, const std::vector<std::size_t>& cols,
                           std::size_t per_column, double* buffer, bool to_buffer) {
    const std::size_t bytes = per_column * sizeof(double);
    for (double* a : arrays)
      for (std::size_t c : cols) {
        double* x = a + c * per_column;
        if (to_buffer) std::memcpy(buffer, x, bytes);
        else std::memcpy(x, buffer, bytes);
        buffer += per_column;
      }
  }

  /// The columns of [lo, hi) along axis a (wrapped) by the block's range along the other
  /// axis, widened by `pad` (the depth, if that axis is divided and already exchanged).
  std::vector<std::size_t> slab(int a, int lo, int hi, int pad) const {
    const hydro::Block& b = block();
    const int o = 1 - a;
    std::vector<std::size_t> out;
    const auto wrap = [](int i, int n) { return static_cast<std::size_t>((i % n + n) % n); };
    for (int i = lo; i < hi; ++i)
      for (int j = b.begin[o] - pad; j < b.end[o] + pad; ++j) {
        const std::size_t x = wrap(a == 0 ? i : j, counts_[0]), y = wrap(a == 0 ? j : i, counts_[1]);
        out.push_back(x * static_cast<std::size_t>(counts_[1]) + y);
      }
    return out;
  }

  /// The columns of an exchange along axis a at depth d: sent from the low and high edges,
  /// received into the ghosts below and above the block.
  using Slabs = std::array<std::vector<std::size_t>, 4>;
  enum { send_low, send_high, recv_low, recv_high };
  Slabs slabs(int a, int d) const {
    const hydro::Block& b = block();
    const int pad = (a == 1 && dims_[0] > 1) ? d : 0;  // the x ghosts, with the y exchange
    return {slab(a, b.begin[a], b.begin[a] + d, pad), slab(a, b.end[a] - d, b.end[a], pad),
            slab(a, b.begin[a] - d, b.begin[a], pad), slab(a, b.end[a], b.end[a] + d, pad)};
  }

  /// The exchange along axis a at depth d: posted (the edges packed, sends and receives
  /// started), then finished (waited for, the ghosts unpacked).
  void post_along(int a, std::span<double* const> arrays, int d) {
    const std::size_t nz = static_cast<std::size_t>(nz_);
    const Slabs& s = slabs_[a][d - 1];
    const std::size_t n = s[send_low].size() * nz * arrays.size();
    for (auto& buf : buffers_) buf.resize(n);
    copy_columns(arrays, s[send_low], nz, buffers_[0].data(), true);
    copy_columns(arrays, s[send_high], nz, buffers_[1].data(), true);
    // tag 0: fills the receiver's high ghosts, tag 1: its low ghosts
    const int count = static_cast<int>(n);
    MPI_Irecv(buffers_[2].data(), count, MPI_DOUBLE, low_[a], 1, cart_, &requests_[0]);
    MPI_Irecv(buffers_[3].data(), count, MPI_DOUBLE, high_[a], 0, cart_, &requests_[1]);
    MPI_Isend(buffers_[0].data(), count, MPI_DOUBLE, low_[a], 0, cart_, &requests_[2]);
    MPI_Isend(buffers_[1].data(), count, MPI_DOUBLE, high_[a], 1, cart_, &requests_[3]);
  }
  void finish_along(int a, std::span<double* const> arrays, int d) {
    const std::size_t nz = static_cast<std::size_t>(nz_);
    const Slabs& s = slabs_[a][d - 1];
    complete(requests_.data(), 4);
    copy_columns(arrays, s[recv_low], nz, buffers_[2].data(), false);
    copy_columns(arrays, s[recv_high], nz, buffers_[3].data(), false);
  }

  std::array<int, 2> counts_;
  int nz_;
  std::array<int, 2> dims_{1, 1};
  MPI_Comm cart_ = MPI_COMM_NULL;
  int rank_ = 0;
  std::array<int, 2> low_{}, high_{};
  std::vector<hydro::Block> blocks_;
  std::vector<std::vector<std::size_t>> columns_;  ///< every process's columns, ascending
  std::array<std::array<Slabs, ghosts>, 2> slabs_;  ///< [axis][depth - 1]
  std::array<std::vector<double>, 4> buffers_;
  std::array<MPI_Request, 4> requests_{};
  // the exchange between halo_begin and halo_end: its arrays, depth and posted axis (-1: none)
  std::vector<double*> pending_arrays_;
  int pending_depth_ = 1, pending_axis_ = -1;
  std::vector<double> recv_;
};

}  // namespace shaken::mpi
