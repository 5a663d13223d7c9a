#pragma once
// One thread's working buffers in scheme M's engine (muscl/engine.hpp): the two ends of a
// vertical line with their ghost cells and the line's face fluxes, the face fluxes of the
// horizontal column faces, and a column of scratch for the optional smoothing. Each thread
// of the engine's team owns one, so that the sweeps can share the columns among threads.

#include <array>
#include <cstddef>
#include <vector>

#include "shaken/hydro/muscl/face_flux.hpp"

namespace shaken::hydro::muscl {

template <int D>
struct LineScratch {
  using LB = LineBuffers<D>;
  static constexpr int nf = D + 2;
  /// a vertical line's ends: cells -2 … 2 and m-3 … m+1 (ghosts mirrored), 10 values
  std::array<std::vector<double>, LB::nbuf> buf;
  std::array<std::array<std::vector<double>, D>, D> gbuf;  ///< their tangential gradients (D > 1)
  std::array<std::vector<double>, nf> flux;           ///< that line's face fluxes
  /// the column faces' fluxes: the first face of a line segment (reused for its last when
  /// the segment is a whole periodic line) and two alternating ones, nz values per field each
  std::array<std::array<std::vector<double>, nf>, 3> planes;
  std::vector<double> h, bar;  ///< the smoothing's column scratch

  void assign(std::size_t nz) {
    for (auto& b : buf) b.assign(10, 0.0);
    for (auto& f : flux) f.assign(nz + 1, 0.0);
    for (auto& p : planes)
      for (auto& f : p) f.assign(nz, 0.0);
    if constexpr (D > 1)
      for (auto& r : gbuf)
        for (auto& c : r) c.assign(10, 0.0);
    h.assign(nz, 0.0);
    bar.assign(nz, 0.0);
  }
  /// The kernel's view of the line buffers (built on use: it points into this object).
  LB line_view() noexcept {
    LB lb{};
    for (int s = 0; s < LB::nbuf; ++s) lb.buf[s] = buf[static_cast<std::size_t>(s)].data();
    for (int b = 0; b < D; ++b)
      for (int c = 0; c < D; ++c)
        lb.grad[b][c] = D > 1 ? gbuf[static_cast<std::size_t>(b)][static_cast<std::size_t>(c)].data() : nullptr;
    for (int f = 0; f < nf; ++f) lb.flux[f] = flux[static_cast<std::size_t>(f)].data();
    return lb;
  }
};

}  // namespace shaken::hydro::muscl
