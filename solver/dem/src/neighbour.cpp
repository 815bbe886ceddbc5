#include "ktgf/solver/dem/neighbour.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

#include <algorithm>
#include <cmath>

namespace ktgf::solver::dem {

namespace {

template <int D>
inline double pair_cut2(const Particles<D>& p, std::size_t i, std::size_t j, double skin) noexcept {
  const double c = p.r[i] + p.r[j] + skin;
  return c * c;
}

template <int D>
inline double dist2(const Particles<D>& p, const Domain<D>& dom, std::size_t i, std::size_t j) noexcept {
  Vec<D> d;
  for (int k = 0; k < D; ++k) d[k] = p.x[k][j] - p.x[k][i];
  dom.minimum_image(d);
  return dot<D>(d, d);
}

}  // namespace

template <int D>
void NeighbourList<D>::build(Particles<D>& p, const Domain<D>& dom, int threads) {
  const std::size_t n = p.size();
  if (dom.sheared()) {
    for (std::size_t i = 0; i < n; ++i) {
      double* xs[D];
      for (int k = 0; k < D; ++k) xs[k] = &p.x[k][i];
      dom.wrap_particle(xs, p.v[0][i]);
    }
  } else {
    for (int k = 0; k < D; ++k)
      if (dom.periodic[k])
        for (auto& xk : p.x[k]) xk = dom.wrap(k, xk);
  }

  for (int k = 0; k < history_size; ++k)  // (a component switched on since the last build starts at 0)
    if (uses_history(k) && history[std::size_t(k)].size() != first.size()) history[std::size_t(k)].assign(first.size(), 0.0);
  // Keep the non-zero history of the old list: the old pairs with history, bucketed by their
  // first (lower) index (counting sort; a lookup scans the few pairs of one particle).
  std::vector<std::uint32_t> old_start(n + 1, 0), old_q;
  {
    std::vector<std::uint8_t> keep(first.size(), 0);
    std::size_t kept = 0;
    for (std::size_t q = 0; q < first.size(); ++q) {
      bool any = touching[q] != 0;
      for (int k = 0; k < history_size; ++k) any = any || (uses_history(k) && history[std::size_t(k)][q] != 0.0);
      if (any && first[q] < n) {
        keep[q] = 1;
        ++old_start[first[q] + 1];
        ++kept;
      }
    }
    for (std::size_t i = 0; i < n; ++i) old_start[i + 1] += old_start[i];
    old_q.resize(kept);
    std::vector<std::uint32_t> fill(old_start.begin(), old_start.end() - 1);
    for (std::size_t q = 0; q < first.size(); ++q)
      if (keep[q]) old_q[fill[first[q]]++] = std::uint32_t(q);
  }
  // the old list moves to the scratch arrays (whose capacity, from the build before, the new
  // list reuses: no reallocation and page faults in steady state)
  std::swap(second, second_prev_);
  std::swap(history, hist_prev_);
  std::swap(touching, touch_prev_);
  const auto& old_second = second_prev_;
  const auto& old_hist = hist_prev_;
  const auto& old_touch = touch_prev_;
  touching.clear();
  first.clear();
  second.clear();
  for (auto& h : history) h.clear();
  auto find_old = [&](std::size_t a, std::size_t b) -> std::size_t {
    for (std::uint32_t k = old_start[a]; k < old_start[a + 1]; ++k)
      if (old_second[old_q[k]] == b) return old_q[k];
    return std::size_t(-1);
  };

  double rmax = 0;
  for (double r : p.r) rmax = std::max(rmax, r);
  const double cutoff = std::max(2 * rmax + skin_ + reach, 1e-300);

  // Grid over the box (periodic axes) or the particles' bounding box (open axes).
  Vec<D> lo{}, ext{};
  for (int k = 0; k < D; ++k) {
    if (dom.periodic[k]) {
      lo[k] = dom.lo[k];
      ext[k] = dom.length(k);
    } else {
      double a = n ? p.x[k][0] : 0.0, b = a;
      for (double xk : p.x[k]) {
        a = std::min(a, xk);
        b = std::max(b, xk);
      }
      lo[k] = a;
      ext[k] = (b - a) * (1 + 1e-12) + 1e-300;
    }
  }
  std::array<long, D> nc{};
  double cell = cutoff;
  const double limit = std::max(64.0, 4.0 * double(n));
  for (int pass = 0; pass < 200; ++pass) {
    double total = 1;
    for (int k = 0; k < D; ++k) {
      nc[k] = std::max(1L, long(std::floor(ext[k] / cell)));
      if (dom.periodic[k] && nc[k] < 3) nc[k] = 1;  // fewer than 3 cells: one cell, no double visits
      total *= double(nc[k]);
    }
    if (total <= limit) break;
    cell *= 1.25;
  }
  std::array<double, D> inv{};
  for (int k = 0; k < D; ++k) inv[k] = double(nc[k]) / ext[k];
  std::size_t ncell = 1;
  for (int k = 0; k < D; ++k) ncell *= std::size_t(nc[k]);

  auto& cell_of = cell_of_;
  auto& start = start_;
  auto& items = items_;
  cell_of.resize(n);
  items.resize(n);
  start.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t c = 0;
    for (int k = D - 1; k >= 0; --k) {
      long ck = long(std::floor((p.x[k][i] - lo[k]) * inv[k]));
      ck = std::clamp(ck, 0L, nc[k] - 1);
      c = c * std::size_t(nc[k]) + std::size_t(ck);
    }
    cell_of[i] = c;
    ++start[c + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) start[c + 1] += start[c];
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) items[fill[cell_of[i]]++] = i;
  }

  // Pairs go to one output per thread (thread 0: the list itself), each thread taking a
  // contiguous range of cells; the outputs are appended in thread order, so the list (order
  // included) is the serial one whatever the thread count.
  struct Out {
    std::vector<std::uint32_t> first, second;
    std::array<std::vector<double>, history_size> history;
    std::vector<std::uint8_t> touching;
  };
  auto emit = [&](Out& o, std::size_t i, std::size_t j) {
    const std::size_t a = std::min(i, j), b = std::max(i, j);
    if (dist2<D>(p, dom, a, b) >= pair_cut2<D>(p, a, b, skin_ + reach)) return;
    o.first.push_back(std::uint32_t(a));
    o.second.push_back(std::uint32_t(b));
    const std::size_t q = find_old(a, b);
    for (std::size_t k = 0; k < history_size; ++k)
      if (uses_history(int(k))) o.history[k].push_back(q == std::size_t(-1) ? 0.0 : old_hist[k][q]);
    o.touching.push_back(q == std::size_t(-1) ? 0 : old_touch[q]);
  };

  // Lees-Edwards: full stencil, each pair emitted from the cell of its lower index; a neighbour
  // row across the y boundary is shifted along x by the offset, covered by 4 cells in x.
  const double w0 = ext[0] / double(nc[0]);
  auto cell_pairs_le = [&](Out& o, std::size_t c) {
    {
      if (start[c] == start[c + 1]) return;
      std::array<long, D> cc{};
      std::size_t rest = c;
      for (int k = 0; k < D; ++k) {
        cc[k] = long(rest % std::size_t(nc[k]));
        rest /= std::size_t(nc[k]);
      }
      std::vector<std::size_t> seen;
      const int nrest = (D == 3) ? 3 : 1;
      for (int oy = -1; oy <= 1; ++oy)
        for (int oz = 0; oz < nrest; ++oz) {
          long cy = cc[1] + oy;
          long x0 = cc[0] - 1, x1 = cc[0] + 1;
          if (cy < 0 || cy >= nc[1]) {
            const double sh = cy < 0 ? dom.le_offset : -dom.le_offset;
            const long base = cc[0] + long(std::floor(sh / w0));
            x0 = base - 1;
            x1 = base + 2;
          }
          cy = (cy % nc[1] + nc[1]) % nc[1];
          std::size_t rowz = 0;
          if constexpr (D == 3) {
            long cz = cc[2] + (oz - 1);
            if (dom.periodic[2]) cz = (cz % nc[2] + nc[2]) % nc[2];
            else if (cz < 0 || cz >= nc[2]) continue;
            rowz = std::size_t(cz) * std::size_t(nc[1]) * std::size_t(nc[0]);
          }
          for (long cx = x0; cx <= x1; ++cx) {
            const long wx = (cx % nc[0] + nc[0]) % nc[0];
            const std::size_t nb = rowz + std::size_t(cy) * std::size_t(nc[0]) + std::size_t(wx);
            if (std::find(seen.begin(), seen.end(), nb) != seen.end()) continue;
            seen.push_back(nb);
            for (std::size_t a = start[c]; a < start[c + 1]; ++a) {
              const std::size_t i = items[a];
              for (std::size_t b = start[nb]; b < start[nb + 1]; ++b)
                if (items[b] > i) emit(o, i, items[b]);
            }
          }
        }
    }
  };
  // Visit each unordered pair of cells once: neighbour offsets on the "upper" half stencil.
  constexpr int nstencil = (D == 3) ? 27 : 9;
  auto cell_pairs = [&](Out& o, std::size_t c) {
    if (start[c] == start[c + 1]) return;  // empty cell: no pairs start here
    std::array<long, D> cc{};
    std::size_t rest = c;
    for (int k = 0; k < D; ++k) {
      cc[k] = long(rest % std::size_t(nc[k]));
      rest /= std::size_t(nc[k]);
    }
    std::array<std::size_t, nstencil> seen;  // neighbour cells already visited from c (wrap may alias)
    int nseen = 0;
    for (int s = 0; s < nstencil; ++s) {
      int code = s;
      std::size_t nb = 0, mul = 1;
      bool ok = true;
      for (int k = 0; k < D; ++k) {
        const long off = long(code % 3) - 1;
        code /= 3;
        long ck = cc[k] + off;
        if (dom.periodic[k]) ck = ck < 0 ? ck + nc[k] : (ck >= nc[k] ? ck - nc[k] : ck);  // off in {-1, 0, 1}
        else if (ck < 0 || ck >= nc[k]) ok = false;
        nb += std::size_t(ck) * mul;
        mul *= std::size_t(nc[k]);
      }
      if (!ok || nb < c || start[nb] == start[nb + 1]) continue;
      if (std::find(seen.begin(), seen.begin() + nseen, nb) != seen.begin() + nseen) continue;
      seen[std::size_t(nseen++)] = nb;
      for (std::size_t a = start[c]; a < start[c + 1]; ++a) {
        const std::size_t i = items[a];
        const std::size_t b0 = (nb == c) ? a + 1 : start[nb];
        for (std::size_t b = b0; b < start[nb + 1]; ++b) emit(o, i, items[b]);
      }
    }
  };
  const int nt = std::max(1, std::min<int>(threads, int(n / 2048) + 1));
  std::vector<Out> outs(static_cast<std::size_t>(nt));
  // thread 0 writes into the list's own (cleared) vectors: no copy in the serial case
  outs[0].first = std::move(first);
  outs[0].second = std::move(second);
  outs[0].history = std::move(history);
  outs[0].touching = std::move(touching);
  auto run_cells = [&](int t) {
    // cells [c0, c1) of thread t: balanced by particle count
    auto cell_at = [&](int u) {
      if (u >= nt) return ncell;
      const std::size_t target = n * std::size_t(u) / std::size_t(nt);
      return std::size_t(std::lower_bound(start.begin(), start.end() - 1, target) - start.begin());
    };
    const std::size_t c0 = t == 0 ? 0 : cell_at(t), c1 = cell_at(t + 1);
    Out& o = outs[std::size_t(t)];
    if (dom.sheared())
      for (std::size_t c = c0; c < c1; ++c) cell_pairs_le(o, c);
    else
      for (std::size_t c = c0; c < c1; ++c) cell_pairs(o, c);
  };
#ifdef _OPENMP
  if (nt > 1) {
#pragma omp parallel for num_threads(nt) schedule(static, 1)
    for (int t = 0; t < nt; ++t) run_cells(t);
  } else {
    run_cells(0);
  }
#else
  run_cells(0);
#endif
  first = std::move(outs[0].first);
  second = std::move(outs[0].second);
  history = std::move(outs[0].history);
  touching = std::move(outs[0].touching);
  for (std::size_t t = 1; t < outs.size(); ++t) {
    first.insert(first.end(), outs[t].first.begin(), outs[t].first.end());
    second.insert(second.end(), outs[t].second.begin(), outs[t].second.end());
    for (std::size_t k = 0; k < history_size; ++k)
      history[k].insert(history[k].end(), outs[t].history[k].begin(), outs[t].history[k].end());
    touching.insert(touching.end(), outs[t].touching.begin(), outs[t].touching.end());
  }
  for (int k = 0; k < D; ++k) x0_[k] = p.x[k];
  le_shift0_ = dom.le_shift_total;
  cutoff_ = 2 * rmax + skin_;
  ++builds;
}

template <int D>
void NeighbourList<D>::renumber(const std::vector<std::uint32_t>& new_of_old) {
  constexpr std::size_t hn = std::size_t(D + spin_dim<D>);  // the normal dashpot force: symmetric
  for (std::size_t q = 0; q < first.size(); ++q) {
    std::uint32_t a = new_of_old[first[q]], b = new_of_old[second[q]];
    if (a > b) {
      std::swap(a, b);
      for (std::size_t k = 0; k < history_size; ++k)
        if (k != hn && uses_history(int(k))) history[k][q] = -history[k][q];
    }
    first[q] = a;
    second[q] = b;
  }
  std::vector<double> tmp;
  for (auto& x0 : x0_) {
    if (x0.size() != new_of_old.size()) continue;
    tmp.resize(x0.size());
    for (std::size_t i = 0; i < x0.size(); ++i) tmp[new_of_old[i]] = x0[i];
    x0.swap(tmp);
  }
}

template <int D>
bool NeighbourList<D>::needs_rebuild(const Particles<D>& p, const Domain<D>& dom) const noexcept {
  return needs_rebuild(p, dom, 0, p.size());
}

template <int D>
bool NeighbourList<D>::needs_rebuild(const Particles<D>& p, const Domain<D>& dom, std::size_t lo,
                                     std::size_t hi) const noexcept {
  const std::size_t n = p.size();
  if (x0_[0].size() != n) return true;
  if (!dom.sheared()) return displaced_beyond_half_skin(p, lo, hi);
  const double gdt = (dom.le_shift_total - le_shift0_) / dom.length(1);  // shear_rate * time since build
  const double budget = 0.5 * (skin_ - std::abs(gdt) * cutoff_);
  if (budget <= 0) return true;
  const double lim2 = budget * budget;
  for (std::size_t i = lo; i < hi; ++i) {
    double d2 = 0;
    for (int k = 0; k < D; ++k) {
      double d = p.x[k][i] - x0_[k][i];
      if (k == 0) d -= gdt * x0_[1][i];
      d2 += d * d;
    }
    if (d2 > lim2) return true;
  }
  return false;
}

template <int D>
bool NeighbourList<D>::displaced_beyond_half_skin(const Particles<D>& p, std::size_t lo, std::size_t hi) const noexcept {
  const double lim2 = 0.25 * skin_ * skin_;
  for (std::size_t i = lo; i < hi; ++i) {
    double d2 = 0;
    for (int k = 0; k < D; ++k) {
      const double d = p.x[k][i] - x0_[k][i];
      d2 += d * d;
    }
    if (d2 > lim2) return true;
  }
  return false;
}

template <int D>
bool NeighbourList<D>::needs_rebuild(const Particles<D>& p) const noexcept {
  if (x0_[0].size() != p.size()) return true;
  return displaced_beyond_half_skin(p, 0, p.size());
}

template <int D>
std::vector<std::pair<std::uint32_t, std::uint32_t>> NeighbourList<D>::brute_force(const Particles<D>& p,
                                                                                  const Domain<D>& dom,
                                                                                  double skin) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      if (dist2<D>(p, dom, i, j) < pair_cut2<D>(p, i, j, skin)) out.emplace_back(std::uint32_t(i), std::uint32_t(j));
  return out;
}

template class NeighbourList<2>;
template class NeighbourList<3>;

}  // namespace ktgf::solver::dem
