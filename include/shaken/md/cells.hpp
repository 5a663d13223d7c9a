#pragma once
// Cell list (physics.md §2.5): cells at least σ wide along every axis (slightly wider,
// so that a contact can never span more than one cell), periodic wrap along horizontal
// axes (and the vertical one for bulk boxes), a vertical extent [0, height] from the
// plate's lowest point to the ceiling. Membership is a doubly linked list per cell
// (O(1) insert/remove, no allocation per event); each cell also holds a copy of its first
// `slots` members (-1 padded, refreshed on every insert/remove), so a neighbour scan reads
// one 16-byte record per cell instead of chasing `next` through the list (a cell rarely has
// more than four members). Memory: 16 bytes per cell + 12 + 4·Dim per particle.

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "shaken/core/error.hpp"
#include "shaken/core/vec.hpp"

namespace shaken::md {

template <int Dim>
class CellList {
 public:
  static constexpr int n_neighbours = Dim == 1 ? 3 : (Dim == 2 ? 9 : 27);
  static constexpr int slots = 4;
  /// The first `slots` members of a cell in list order (head first), -1 past the end.
  using Slots = std::array<std::int32_t, slots>;

  CellList() = default;
  /// lengths: box per axis (vertical = height); periodic: which axes wrap; cells at least
  /// min_width (in σ) wide (neighbour lists with a skin need σ + 2 skin).
  CellList(const std::array<double, Dim>& lengths, const std::array<bool, Dim>& periodic,
           std::size_t n_particles, double min_width = 1.0) {
    static const char* names[] = {"Lx", "Ly", "Lz"};
    std::int64_t total = 1;
    const double w = min_width * 1.000001;
    for (int a = 0; a < Dim; ++a) {
      len_[a] = lengths[a];
      inv_len_[a] = 1.0 / lengths[a];
      periodic_[a] = periodic[a];
      n_[a] = static_cast<int>(std::floor(lengths[a] / w));
      if (n_[a] < 1) n_[a] = 1;
      if (periodic[a] && n_[a] < 3)
        throw InvalidParameter(Dim == 1 ? "L" : names[a], lengths[a],
                               "[" + InvalidParameter::format(3.0 * w) +
                                   ", inf) (periodic axes need 3 cells of width >= " +
                                   (min_width == 1.0 ? std::string("sigma")
                                                     : InvalidParameter::format(min_width)) +
                                   ")");
      w_[a] = lengths[a] / n_[a];
      inv_w_[a] = 1.0 / w_[a];
      stride_[a] = static_cast<int>(total);
      total *= n_[a];
    }
    if (total > (std::int64_t(1) << 31))
      throw InvalidParameter("cells", std::to_string(total), "at most 2^31 cells");
    first_.assign(static_cast<std::size_t>(total), empty_slots());
    next_.assign(n_particles, -1);
    prev_.assign(n_particles, -1);
    cell_.assign(n_particles, 0);
    coord_.assign(n_particles, {});
  }

  int cells(int a) const noexcept { return n_[a]; }
  double width(int a) const noexcept { return w_[a]; }
  double length(int a) const noexcept { return len_[a]; }
  double inv_length(int a) const noexcept { return inv_len_[a]; }
  bool periodic(int a) const noexcept { return periodic_[a]; }
  /// The minimum image of a separation dx along periodic axis a: dx − L round(dx / L).
  double minimum_image(int a, double dx) const noexcept {
    return dx - len_[a] * std::nearbyint(dx * inv_len_[a]);
  }
  std::size_t n_cells() const noexcept { return first_.size(); }
  const std::array<int, Dim>& coord(int i) const noexcept { return coord_[i]; }
  std::size_t memory_bytes() const noexcept {
    return first_.capacity() * sizeof(Slots) + next_.capacity() * 4 + prev_.capacity() * 4 +
           cell_.capacity() * 4 + coord_.capacity() * sizeof(std::array<int, Dim>);
  }

  /// Cell coordinate containing position x along axis a (clamped into range).
  int locate(int a, double x) const noexcept {
    int c = static_cast<int>(std::floor(x * inv_w_[a]));
    if (c < 0) c = 0;
    if (c >= n_[a]) c = n_[a] - 1;
    return c;
  }

  void clear() { std::fill(first_.begin(), first_.end(), empty_slots()); }

  void insert(int i, const std::array<int, Dim>& c) {
    int flat = 0;
    for (int a = 0; a < Dim; ++a) flat += c[a] * stride_[a];
    coord_[i] = c;
    cell_[i] = flat;
    prev_[i] = -1;
    next_[i] = first_[flat][0];
    if (next_[i] >= 0) prev_[next_[i]] = i;
    first_[flat][0] = i;
    refresh(flat);
  }
  void insert_at(int i, const Vec<Dim>& r) {
    std::array<int, Dim> c;
    for (int a = 0; a < Dim; ++a) c[a] = locate(a, r[a]);
    insert(i, c);
  }
  void remove(int i) {
    if (prev_[i] >= 0) next_[prev_[i]] = next_[i];
    else first_[cell_[i]][0] = next_[i];
    if (next_[i] >= 0) prev_[next_[i]] = prev_[i];
    refresh(cell_[i]);
  }
  /// Moves particle i one cell along axis a (dir = ±1). Returns the wrap shift of the
  /// coordinate (−L, 0 or +L) that the caller must add to the position.
  double move(int i, int a, int dir) {
    std::array<int, Dim> c = coord_[i];
    c[a] += dir;
    double shift = 0.0;
    if (c[a] < 0) {
      c[a] += n_[a];
      shift = len_[a];
    } else if (c[a] >= n_[a]) {
      c[a] -= n_[a];
      shift = -len_[a];
    }
    remove(i);
    insert(i, c);
    return shift;
  }

  /// Whether any of the 3^Dim cells around c is a periodic image (c on a periodic face);
  /// otherwise every shift for_neighbour_cells / for_slab_cells passes is 0.
  bool wraps_around(const std::array<int, Dim>& c) const noexcept {
    int w = 0;  // branch-free: bitwise on 0/1 ints (clang warns on bitwise bool operands)
    for (int a = 0; a < Dim; ++a)
      w |= int{periodic_[a]} & (int{c[a] == 0} | int{c[a] == n_[a] - 1});
    return w != 0;
  }

  /// First particle of cell `flat` (-1 if empty) and the next one after j in its cell.
  int head(int flat) const noexcept { return first_[flat][0]; }
  int next(int j) const noexcept { return next_[j]; }
  /// The first `slots` members of cell `flat` (list order, -1 padded); the rest follow
  /// next(first(flat)[slots - 1]).
  const Slots& first(int flat) const noexcept { return first_[flat]; }

  /// Calls f(flat, shift) for every existing cell of the 3^Dim around cell c, where shift
  /// is the periodic image offset to add to the positions of that cell's particles. The
  /// order is that of the offsets {-1, 0, 1}^Dim with axis 0 fastest.
  template <class F>
  void for_neighbour_cells(const std::array<int, Dim>& c, F&& f) const {
    for_cells_around(c, -1, 0, f);
  }

  /// Like for_neighbour_cells, but only the slab of cells at offset `dir` along `axis` (the
  /// cells that came into range after a move of the centre cell by `dir` along `axis`).
  template <class F>
  void for_slab_cells(const std::array<int, Dim>& c, int axis, int dir, F&& f) const {
    for_cells_around(c, axis, dir, f);
  }

  /// Calls f(j, shift) for every particle j in the 3^Dim cells around cell c, where shift
  /// is the periodic image offset to add to j's position.
  template <class F>
  void for_neighbours(const std::array<int, Dim>& c, F&& f) const {
    for_neighbour_cells(c, [&](int flat, const Vec<Dim>& shift) {
      for (int j = first_[flat][0]; j >= 0; j = next_[j]) f(j, shift);
    });
  }

  /// Like for_neighbours, but only the slab of cells at offset `dir` along `axis`.
  template <class F>
  void for_slab(const std::array<int, Dim>& c, int axis, int dir, F&& f) const {
    for_slab_cells(c, axis, dir, [&](int flat, const Vec<Dim>& shift) {
      for (int j = first_[flat][0]; j >= 0; j = next_[j]) f(j, shift);
    });
  }

 private:
  /// The cells around c in the order of for_neighbour_cells (axis 0 fastest), along
  /// `axis` (if >= 0) only those at offset `dir`. Per axis, the three neighbouring
  /// coordinates (wrapped), their image shifts and whether they exist are tabulated once;
  /// the 3^Dim combinations are then nested loops (no per-cell table walk).
  template <class F>
  void for_cells_around(const std::array<int, Dim>& c, int axis, int dir, F& f) const {
    Axes t;
    for (int a = 0; a < Dim; ++a)
      for (int o = 0; o < 3; ++o) {
        int x = c[a] + o - 1;
        double s = 0.0;
        bool valid = a != axis || o == dir + 1;
        if (x < 0) {
          valid = valid && periodic_[a];
          x += n_[a];
          s = -len_[a];
        } else if (x >= n_[a]) {
          valid = valid && periodic_[a];
          x -= n_[a];
          s = len_[a];
        }
        t.idx[a][o] = x * stride_[a];
        t.shift[a][o] = s;
        t.ok[a][o] = valid;
      }
    Vec<Dim> shift;
    visit_cells<Dim - 1>(t, 0, shift, f);
  }
  struct Axes {
    int idx[Dim][3];
    double shift[Dim][3];
    bool ok[Dim][3];
  };
  template <int A, class F>
  static void visit_cells(const Axes& t, int flat, Vec<Dim>& shift, F& f) {
#pragma GCC unroll 3
    for (int o = 0; o < 3; ++o) {
      if (!t.ok[A][o]) continue;
      shift[A] = t.shift[A][o];
      if constexpr (A == 0) f(flat + t.idx[0][o], static_cast<const Vec<Dim>&>(shift));
      else visit_cells<A - 1>(t, flat + t.idx[A][o], shift, f);
    }
  }

  static constexpr Slots empty_slots() noexcept {
    Slots s{};
    s.fill(-1);
    return s;
  }
  /// Re-reads the first `slots` members of cell `flat` from its list.
  void refresh(int flat) noexcept {
    Slots& s = first_[flat];
    int j = s[0];
    for (int k = 1; k < slots; ++k) {
      j = j >= 0 ? next_[j] : -1;
      s[k] = j;
    }
  }

  std::array<double, Dim> len_{}, inv_len_{}, w_{}, inv_w_{};
  std::array<int, Dim> n_{}, stride_{};
  std::array<bool, Dim> periodic_{};
  std::vector<Slots> first_;
  std::vector<std::int32_t> next_, prev_, cell_;
  std::vector<std::array<int, Dim>> coord_;
};

}  // namespace shaken::md
