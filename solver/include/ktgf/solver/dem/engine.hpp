// The soft-sphere DEM engine: velocity Verlet for translation and rotation, linked-cell Verlet
// lists, periodic axes and plane walls (walls use the same contact kernels as pairs), and the
// energy books. One instantiation per (dimension, normal, tangential, rolling, cohesion) choice:
// every slot is resolved at compile time, so a `None` term costs nothing in the contact loop.
// OpenMP (when the build has it): a step is two team passes, (1) the opening half kick, drift,
// force reset and rebuild test over each thread's particle range, and (2) the pair loop split
// over the pairs (forces of threads >= 1 into private buffers, added back only where they wrote),
// walls and closing kick over the particle ranges; a list rebuild between the two splits its cell
// sweep over the team (NeighbourList::build). threads = 1 runs the same arithmetic serially.
#pragma once
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <ctime>
#include <functional>
#include <vector>

#include "ktgf/solver/dem/domain.hpp"
#include "ktgf/solver/dem/models.hpp"
#include "ktgf/solver/dem/neighbour.hpp"
#include "ktgf/solver/dem/particles.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace ktgf::solver::dem {

template <int D, class Normal, class Tangential = NoTangential, class Rolling = NoRolling,
          class Cohesion = NoCohesion>
class Engine {
 public:
  using Dashpot = dashpot_t<Normal>;
  using normal_type = Normal;
  using tangential_type = Tangential;
  using rolling_type = Rolling;
  using cohesion_type = Cohesion;
  static constexpr int dim = D;
  static constexpr int S = spin_dim<D>;

  Particles<D> p;
  Domain<D> dom;
  NeighbourList<D> nl;
  Normal normal{};
  Dashpot dashpot{};                  ///< particle-particle dashpot
  std::vector<Dashpot> wall_dashpot;  ///< one per wall (its own restitution)
  [[no_unique_address]] Tangential tangential{};
  std::vector<Tangential> wall_tangential;  ///< one per wall (its own friction)
  [[no_unique_address]] Rolling rolling{};
  [[no_unique_address]] Cohesion cohesion{};  ///< pairs and walls; acts up to cohesion.s_cut beyond contact
  /// OpenMP threads of the force loop and the integrator (1: serial, the default; 0: the OpenMP
  /// default, OMP_NUM_THREADS). Opt-in because a team on oversubscribed cores waits at every
  /// barrier (measured 40x slower on 2 cores at load 17). Systems below parallel_min particles
  /// always run serial. A given thread count gives the same result run after run; different
  /// counts differ by the round-off of the force sums.
  int threads = 1;
  std::size_t parallel_min = 4096;
  /// Spatial sort: at init() and at every sort_every-th neighbour-list rebuild the particles are
  /// renumbered in the list's cell order (z-major, then y, then x), so that pair partners are
  /// near in memory (as LAMMPS' atom_modify sort). Every per-particle array moves with them:
  /// Particles (permute), the wall contact history and contact flags, the pair list and its
  /// history (NeighbourList::renumber), and ids(). 0 (the default): never; the particle order
  /// then stays the order of insertion. A scene that keeps its own per-particle data, or
  /// addresses a particle by its index after init(), maps through ids() / slot_of() or leaves
  /// this at 0. A sort changes the order of the force sums (round-off), not the physics.
  int sort_every = 0;
  std::uint64_t sorts = 0;  ///< spatial sorts done
  /// The original index (slot at init()) of the particle now in slot s.
  [[nodiscard]] const std::vector<std::uint32_t>& ids() const noexcept { return ids_; }
  /// The slot now holding the particle that was in slot `original` at init().
  [[nodiscard]] std::size_t slot_of(std::size_t original) const noexcept { return slot_[original]; }
  /// Wall time per phase of step() [s], accumulated while `profile` is set (for benchmarks).
  struct PhaseTimes {
    double integrate = 0;  ///< opening half kick, drift, rebuild test, force reset
    double build = 0;      ///< neighbour-list rebuilds
    double forces = 0;     ///< pair loop, buffer reduction, walls, closing half kick
    double books = 0;      ///< tallies into the books, body force
    /// CPU time of each team thread's own work [s]: the integrator pass, its pair range, its
    /// reduction + walls + closing kick (waits at barriers excluded). On a loaded machine the
    /// wall times above include preemption; max over threads of these does not.
    std::vector<std::array<double, 3>> thread_cpu;
  };
  bool profile = false;
  PhaseTimes phase_times;
  Vec<D> gravity{};
  double dt = 0;
  double time = 0;
  std::uint64_t steps = 0;
  std::uint64_t pair_collisions = 0, wall_collisions = 0;  ///< contacts begun
  Books books;
  /// Force the particles exert on each wall at the last force evaluation [N] (the wall load).
  std::vector<Vec<D>> wall_load;
  /// Optional extra body forces (drag, pressure gradient), called once per force evaluation:
  /// adds to p.f and returns the power sum F . v of what it added [W] (for the books).
  std::function<double(Particles<D>&, double time)> body_force;

  /// Call after particles, domain, models and dt are set: first neighbour build and forces.
  void init() {
    wall_hist_.assign(dom.walls.size(), {});
    wall_touch_.assign(dom.walls.size(), std::vector<std::uint8_t>(p.size(), 0));
    for (auto& h : wall_hist_)
      for (auto& c : h) c.assign(p.size(), 0.0);
    if constexpr (has_cohesion<Cohesion>) nl.reach = std::max(nl.reach, cohesion.s_cut);
    // the pair history this contact model reads and writes (the others stay empty)
    std::uint32_t used = 1u << HS;
    for (int k = 0; k < D; ++k)
      if constexpr (has_tangential<Tangential>) used |= (1u << k) | (1u << (HS + 1 + k));
    for (int k = 0; k < S; ++k) {
      if constexpr (rolling_has_spring<Rolling>) used |= 1u << (D + k);
      if constexpr (has_rolling<Rolling>) used |= 1u << (HS + 1 + D + k);
    }
    nl.history_used = used;
    ids_.resize(p.size());
    slot_.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) ids_[i] = slot_[i] = std::uint32_t(i);
    builds_since_sort_ = 0;
    nl.build(p, dom);
    if (sort_every > 0) sort_particles();
    compute_forces();
    update_kinetic();
  }

  /// One velocity-Verlet step.
  void step() {
    const std::size_t n = p.size();
    const int nt = team();
    const double t0 = profile ? now() : 0.0;
    dom.advance_shear(dt);  // only the Lees-Edwards offset: the rebuild test below needs it
    flags_.assign(std::size_t(nt), Flag{});
    if (profile && phase_times.thread_cpu.size() < std::size_t(nt)) phase_times.thread_cpu.resize(std::size_t(nt));
    on_team(nt, [&](int t, int team_n) {
      const double c0 = profile ? thread_cpu_now() : 0.0;
      const std::size_t lo = split(n, t, team_n), hi = split(n, t + 1, team_n);
      kick_drift_reset(0.5 * dt, lo, hi);
      const bool moved = nl.needs_rebuild(p, dom, lo, hi);
      flags_[std::size_t(t)].moved = moved;
      if (profile) add_cpu(t, 0, c0);
    });
    bool rebuild = false;
    for (const auto& f : flags_) rebuild = rebuild || f.moved;
    const double t1 = profile ? now() : 0.0;
    if (rebuild) {
      nl.build(p, dom, nt);
      if (sort_every > 0 && ++builds_since_sort_ >= sort_every) {
        builds_since_sort_ = 0;
        sort_particles();
      }
    }
    const double t2 = profile ? now() : 0.0;
    compute_forces(0.5 * dt, true);  // and the closing half kick
    time += dt;
    ++steps;
    if (profile) {
      phase_times.integrate += t1 - t0;
      phase_times.build += t2 - t1;
    }
  }

  /// Kinetic energies into the books (called by init and on demand).
  void update_kinetic() noexcept {
    double kt = 0, kr = 0, pot = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      double v2 = 0, w2 = 0;
      for (int k = 0; k < D; ++k) {
        v2 += p.v[k][i] * p.v[k][i];
        pot -= p.m[i] * gravity[k] * p.x[k][i];
      }
      for (int k = 0; k < S; ++k) w2 += p.w[k][i] * p.w[k][i];
      kt += 0.5 * p.m[i] * v2;
      kr += 0.5 * w2 / p.inv_i[i];
    }
    books.ke_trans = kt;
    books.ke_rot = kr;
    books.potential = pot;
  }

  /// Granular temperature T = sum m |v - V|^2 / (D sum m) (mass-weighted, V the mean velocity).
  [[nodiscard]] double granular_temperature() const noexcept {
    Vec<D> mom{};
    double mt = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      mt += p.m[i];
      for (int k = 0; k < D; ++k) mom[k] += p.m[i] * p.v[k][i];
    }
    double s = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (int k = 0; k < D; ++k) {
        const double c = p.v[k][i] - mom[k] / mt;
        s += p.m[i] * c * c;
      }
    return s / (D * mt);
  }

  [[nodiscard]] Vec<D> momentum() const noexcept {
    Vec<D> mom{};
    for (std::size_t i = 0; i < p.size(); ++i)
      for (int k = 0; k < D; ++k) mom[k] += p.m[i] * p.v[k][i];
    return mom;
  }

 private:
  static constexpr bool spins = has_tangential<Tangential> || has_rolling<Rolling>;
  static constexpr int HS = D + S;          ///< spring history per contact: tangential xi, rolling theta
  static constexpr int H = 2 * (D + S) + 1;  ///< and the dashpot forces of the last step (normal, tangential, rolling)
  static_assert(H == NeighbourList<D>::history_size);
  std::vector<std::array<std::vector<double>, H>> wall_hist_;  // [wall][component][particle]
  std::vector<std::vector<std::uint8_t>> wall_touch_;
  // Every per-particle array of the engine is listed in sort_particles().
  std::vector<std::uint32_t> ids_, slot_;  // original index of each slot, and its inverse
  int builds_since_sort_ = 0;

  /// Renumber the particles in the cell order of the list just built (see sort_every).
  void sort_particles() {
    ++sorts;
    renumber(nl.cell_order());
  }

 public:
  /// Renumber the particles between steps: slot s takes the particle from slot order[s] (any
  /// permutation; the spatial sort passes the cell order). Every per-particle array of the
  /// engine, the pair list and its history (NeighbourList::renumber) and ids() follow.
  template <class Index>
  void renumber(const std::vector<Index>& order) {
    const std::size_t n = p.size();
    if (order.size() != n) return;
    bool identity = true;
    for (std::size_t s = 0; s < n && identity; ++s) identity = std::size_t(order[s]) == s;
    if (identity) return;
    if (ids_.size() != n) {  // (before init)
      ids_.resize(n);
      slot_.resize(n);
      for (std::size_t i = 0; i < n; ++i) ids_[i] = slot_[i] = std::uint32_t(i);
    }
    std::vector<std::uint32_t> new_of_old(n);
    for (std::size_t s = 0; s < n; ++s) new_of_old[std::size_t(order[s])] = std::uint32_t(s);
    p.permute(order);
    std::vector<double> tmp(n);
    for (auto& wh : wall_hist_)
      for (auto& h : wh) {
        for (std::size_t s = 0; s < n; ++s) tmp[s] = h[std::size_t(order[s])];
        h.swap(tmp);
      }
    std::vector<std::uint8_t> tb(n);
    for (auto& wt : wall_touch_) {
      for (std::size_t s = 0; s < n; ++s) tb[s] = wt[std::size_t(order[s])];
      wt.swap(tb);
    }
    std::vector<std::uint32_t> id(n);
    for (std::size_t s = 0; s < n; ++s) id[s] = ids_[std::size_t(order[s])];
    ids_.swap(id);
    for (std::size_t s = 0; s < n; ++s) slot_[ids_[s]] = std::uint32_t(s);
    nl.renumber(new_of_old);
  }

 private:
  /// What one thread adds up in a force evaluation (summed in thread order: deterministic).
  struct alignas(64) Tally {
    double elastic = 0, cohesive = 0, diss_normal = 0, diss_tangential = 0, diss_sliding = 0, diss_rolling = 0;
    double work_stiffness = 0;
    std::uint64_t pair_collisions = 0, wall_collisions = 0;
    std::vector<Vec<D>> wall_load;
  };
  /// Where a thread writes forces and torques: the particle arrays (thread 0, or serial) or
  /// its private buffer (threads >= 1), added to the particles after the pair loop.
  struct Sink {
    std::array<double*, D> f{};
    std::array<double*, S> t{};
    std::vector<std::uint32_t>* touched = nullptr;  ///< buffers: the particles written, for the reduction
    void mark(std::size_t i, std::size_t j) const {
      if (touched) {
        touched->push_back(std::uint32_t(i));
        touched->push_back(std::uint32_t(j));
      }
    }
  };
  std::vector<Tally> tallies_;
  std::vector<std::array<std::vector<double>, D + S>> buf_;  // [thread][component][particle], kept zero
  std::vector<std::vector<std::uint32_t>> touched_;           // [thread]: particles written in buf_
  struct alignas(64) Flag {
    bool moved = false;
  };
  std::vector<Flag> flags_;
  static double now() noexcept {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }
  static double thread_cpu_now() noexcept {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
  }
  void add_cpu(int t, int phase, double c0) noexcept {
    phase_times.thread_cpu[std::size_t(t)][std::size_t(phase)] += thread_cpu_now() - c0;
  }

  /// Threads for this particle count (1 without OpenMP or below parallel_min).
  [[nodiscard]] int team() const noexcept {
#ifdef _OPENMP
    if (p.size() < parallel_min) return 1;
    const int t = threads > 0 ? threads : omp_get_max_threads();
    return t > 1 ? t : 1;
#else
    return 1;
#endif
  }
  static std::size_t split(std::size_t n, int t, int nt) noexcept { return n * std::size_t(t) / std::size_t(nt); }

  /// Run body(thread, team size) on a team of nt threads (directly when nt = 1).
  template <class F>
  void on_team(int nt, F&& body) {
#ifdef _OPENMP
    if (nt > 1) {
#pragma omp parallel num_threads(nt)
      body(omp_get_thread_num(), omp_get_num_threads());
      return;
    }
#endif
    body(0, 1);
  }

  void kick_range(double h, std::size_t lo, std::size_t hi) noexcept {
    for (int k = 0; k < D; ++k) {
      double* __restrict v = p.v[k].data();
      const double* __restrict f = p.f[k].data();
      const double* __restrict im = p.inv_m.data();
      for (std::size_t i = lo; i < hi; ++i) v[i] += h * f[i] * im[i];
    }
    if constexpr (spins) {
      for (int k = 0; k < S; ++k) {
        double* __restrict w = p.w[k].data();
        const double* __restrict t = p.t[k].data();
        const double* __restrict ii = p.inv_i.data();
        for (std::size_t i = lo; i < hi; ++i) w[i] += h * t[i] * ii[i];
      }
    }
  }
  /// The opening half kick, the drift and the force reset in one pass per component (v, x, f
  /// read once; the same arithmetic as kick_range, drift_range, reset_forces in turn).
  void kick_drift_reset(double h, std::size_t lo, std::size_t hi) noexcept {
    for (int k = 0; k < D; ++k) {
      double* __restrict v = p.v[k].data();
      double* __restrict x = p.x[k].data();
      double* __restrict f = p.f[k].data();
      const double* __restrict im = p.inv_m.data();
      const double* __restrict m = p.m.data();
      const double g = gravity[k], step = dt;
      for (std::size_t i = lo; i < hi; ++i) {
        const double vi = v[i] + h * f[i] * im[i];
        v[i] = vi;
        x[i] += step * vi;
        f[i] = m[i] * g;
      }
    }
    if constexpr (spins) {
      for (int k = 0; k < S; ++k) {
        double* __restrict w = p.w[k].data();
        double* __restrict t = p.t[k].data();
        const double* __restrict ii = p.inv_i.data();
        for (std::size_t i = lo; i < hi; ++i) {
          w[i] += h * t[i] * ii[i];
          t[i] = 0.0;
        }
      }
    }
  }
  /// Force = gravity, torque = 0 on [lo, hi) (the start of a force evaluation).
  void reset_forces(std::size_t lo, std::size_t hi) noexcept {
    for (int k = 0; k < D; ++k) {
      double* __restrict f = p.f[k].data();
      const double* __restrict m = p.m.data();
      const double g = gravity[k];
      for (std::size_t i = lo; i < hi; ++i) f[i] = m[i] * g;
    }
    if constexpr (spins)
      for (int k = 0; k < S; ++k) std::fill(p.t[k].begin() + std::ptrdiff_t(lo), p.t[k].begin() + std::ptrdiff_t(hi), 0.0);
  }
  void drift_range(std::size_t lo, std::size_t hi) noexcept {
    for (int k = 0; k < D; ++k) {
      double* __restrict x = p.x[k].data();
      const double* __restrict v = p.v[k].data();
      for (std::size_t i = lo; i < hi; ++i) x[i] += dt * v[i];
    }
  }

  struct ContactOut {
    Vec<D> f{};   ///< force on i
    Vec<D> ft{};  ///< tangential part
    double fn = 0;  ///< repulsive normal force (>= 0) for the Coulomb and rolling limits
    double vn = 0;  ///< approach speed (> 0 approaching)
  };

  /// The contact one step earlier (exact: x_n = x_{n+1} - dt v_{n+1/2}), for the spring books:
  /// overlap, and the rates of the stored springs against the old normal with the current
  /// (half-step) velocities: xi_n . v_c(n_n), theta_n . (w_i - w_j).
  struct Prev {
    double delta = 0;
    double xo_vo = 0, tho_wo = 0;
    /// dt/2 times the power the last step's dashpot forces (history HS..H-1) dissipate with the
    /// current velocities: the opening half kick they still act on (the closing one is booked there)
    double dash_n = 0, dash_t = 0, dash_r = 0;
  };
  /// The dashpot forces of this step, kept for the next step's books (history HS..H-1):
  /// normal eta v_n (force on i -eta v_n n), tangential eta_t v_t, rolling torque (EPSD c_r w_r,
  /// constant torque M w_r/|w_r|).
  struct Dash {
    double n = 0;
    Vec<D> t{};
    Spin<D> r{};
  };
  struct SpringBook {
    double work = 0;  ///< energy put into the spring from outside the force work (stiffness change, rotation)
    double loss = 0;  ///< energy lost at the slip / plastic limit (>= 0 up to round-off)
  };
  /// Books of a history spring (tangential xi or rolling theta) over one step, consistent with
  /// velocity Verlet: the spring force -k x acts at step n (k0, x_n) and n+1 (k1, x_{n+1}) on a
  /// half kick each with the same half-step rate v, so the particles put the work
  /// W = dt/2 (k0 x_n . v_o + k1 x_{n+1} . v) into the spring (the trapezoidal rule the
  /// integrator itself applies). Stored energy 1/2 k x^2 changes by dE = W + work - loss:
  ///   stick: work = dE - W exactly: 1/2 (k1 - k0) x_r . (x_r + v dt) (stiffness change, the
  ///          midpoint form) + dt/2 k0 (x_r . v - x_n . v_o) (rotation with the contact plane);
  ///   slip:  work as for stick on the trial step, loss = W + work - dE.
  /// (1/2 dk |x_n|^2 with the endpoint force, as booked before, leaves an O(dt) error per contact.)
  template <int M>
  SpringBook spring_book(double k0, double xo2, double xo_vo, double k1, const std::array<double, M>& xr,
                         const std::array<double, M>& x1, const std::array<double, M>& v, bool slip) const noexcept {
    const double h = 0.5 * dt;
    double x1v = 0, x12 = 0, xrv = 0, xr2 = 0;
    for (int k = 0; k < M; ++k) {
      x1v += x1[k] * v[k];
      x12 += x1[k] * x1[k];
      xrv += xr[k] * v[k];
      xr2 += xr[k] * xr[k];
    }
    const double w_in = h * (k0 * xo_vo + k1 * x1v);
    const double de = 0.5 * k1 * x12 - 0.5 * k0 * xo2;
    SpringBook b;
    if (!slip) {
      b.work = de - w_in;
    } else {
      b.work = 0.5 * (k1 - k0) * (xr2 + xrv * dt) + h * k0 * (xrv - xo_vo);
      b.loss = w_in + b.work - de;
    }
    return b;
  }

  /// Everything a contact adds, given the geometry; shared by pairs and walls.
  /// n: unit normal from i towards the partner; delta > 0; vc: contact-point velocity of i
  /// relative to the partner. The torque on i is r_i n x F_t, the partner's (for a pair) r_j n x F_t.
  template <class Tang>
  ContactOut contact_force(const Vec<D>& n, double delta, double r_eff, double m_eff, const Vec<D>& vc,
                           const Dashpot& dp, const Tang& tang, Vec<D>& xi, const Prev& pv, Dash& dash,
                           Tally& tl) const noexcept {
    ContactOut o;
    const double vn = dot<D>(vc, n);  // > 0: approaching
    const double fel = normal.force(delta, r_eff);
    const double eta = dp.eta(m_eff, delta, r_eff);
    const double fn = fel + eta * vn;
    tl.elastic += normal.energy(delta, r_eff);
    // the dashpot force eta v_n acts on this step's closing half kick and the next opening one
    tl.diss_normal += 0.5 * dt * eta * vn * vn + pv.dash_n;
    dash.n = eta * vn;
    for (int k = 0; k < D; ++k) o.f[k] = -fn * n[k];
    o.fn = fn > 0 ? fn : 0.0;
    o.vn = vn;
    if constexpr (has_tangential<Tang>) {
      Vec<D> vt;
      for (int k = 0; k < D; ++k) vt[k] = vc[k] - vn * n[k];
      const double xo2 = dot<D>(xi, xi);
      rotate_into_plane(xi, n);
      const Vec<D> xr = xi;
      const auto& law = tangential_law(tang, delta, r_eff);
      double k_old = law.k_t;
      if constexpr (tangential_stiffness_varies<Tang>) k_old = tangential_law(tang, std::max(pv.delta, 0.0), r_eff).k_t;
      const auto st = law.template update<double, std::size_t(D)>(xi, vt, dt, o.fn, o.ft);
      // the dashpot part -eta_t v_t of F_t, on stick and slip steps alike (two half kicks as normal)
      tl.diss_tangential += 0.5 * dt * law.eta_t * dot<D>(vt, vt) + pv.dash_t;
      for (int k = 0; k < D; ++k) dash.t[k] = law.eta_t * vt[k];
      const SpringBook sb = spring_book<D>(k_old, xo2, pv.xo_vo, law.k_t, xr, xi, vt, st.sliding);
      tl.work_stiffness += sb.work;
      tl.diss_sliding += sb.loss;
      tl.elastic += law.energy(dot<D>(xi, xi));
      for (int k = 0; k < D; ++k) o.f[k] += o.ft[k];
    }
    return o;
  }

  /// Remove the normal component of a stored spring (3D: rotate it into the current tangent
  /// plane) keeping its length. For a rotation spring (S = 1 in 2D) nothing to do.
  template <std::size_t M>
  static void rotate_into_plane(std::array<double, M>& xi, const Vec<D>& n) noexcept {
    if constexpr (int(M) == D) {
      const double xn = dot<D>(xi, n), x2 = dot<D>(xi, xi);
      if (x2 > 0) {
        for (int k = 0; k < D; ++k) xi[k] -= xn * n[k];
        const double y2 = dot<D>(xi, xi);
        if (y2 > 0) {
          const double s = std::sqrt(x2 / y2);
          for (int k = 0; k < D; ++k) xi[k] *= s;
        }
      }
    }
  }

  /// Relative rolling velocity w_i - w_j, without its twisting component (3D).
  [[nodiscard]] Spin<D> rolling_velocity(std::size_t i, std::size_t j, const Vec<D>& nv) const noexcept {
    Spin<D> wr;
    for (int k = 0; k < S; ++k) wr[k] = p.w[k][i] - (j == std::size_t(-1) ? 0.0 : p.w[k][j]);
    if constexpr (D == 3) {
      double wn = 0;
      for (int k = 0; k < 3; ++k) wn += wr[k] * nv[k];
      for (int k = 0; k < 3; ++k) wr[k] -= wn * nv[k];
    }
    return wr;
  }

  /// Rolling torque on i (the partner receives the opposite). theta: the EPSD spring.
  Spin<D> rolling_torque(std::size_t i, std::size_t j, const Vec<D>& nv, double delta, double fn, double r_eff,
                         Spin<D>& theta, const Prev& pv, Dash& dash, Tally& tl) const noexcept {
    const Spin<D> wr = rolling_velocity(i, j, nv);
    double w2 = 0;
    for (int k = 0; k < S; ++k) w2 += wr[k] * wr[k];
    Spin<D> m{};
    if constexpr (rolling_has_spring<Rolling>) {
      double to2 = 0;
      for (int k = 0; k < S; ++k) to2 += theta[k] * theta[k];
      if constexpr (D == 3) rotate_into_plane(theta, nv);
      const Spin<D> tr = theta;
      auto arm = [&](std::size_t q) { return 1.0 / (1.0 / p.inv_i[q] + p.m[q] * p.r[q] * p.r[q]); };
      const double i_r = contact::Epsd::inertia(arm(i), j == std::size_t(-1) ? 0.0 : arm(j));
      const double kr = rolling.stiffness(normal.stiffness(delta, r_eff), r_eff);
      double kr_old = kr;
      if constexpr (normal_stiffness_varies<Normal>)
        kr_old = rolling.stiffness(normal.stiffness(std::max(pv.delta, 0.0), r_eff), r_eff);
      const double cr = rolling.damping(kr, i_r);
      const auto st = rolling.template update<double, std::size_t(S)>(theta, wr, dt, kr, cr, rolling.limit(fn, r_eff), m);
      // the spring part -k_r theta by the midpoint books; the dashpot (off when plastic) by its power
      const SpringBook sb = spring_book<S>(kr_old, to2, pv.tho_wo, kr, tr, theta, wr, st.plastic);
      tl.work_stiffness += sb.work;
      tl.diss_rolling += sb.loss + (st.plastic ? 0.0 : 0.5 * dt * cr * w2) + pv.dash_r;
      for (int k = 0; k < S; ++k) dash.r[k] = st.plastic ? 0.0 : cr * wr[k];
      double t2 = 0;
      for (int k = 0; k < S; ++k) t2 += theta[k] * theta[k];
      tl.elastic += rolling.energy(kr, t2);
    } else {
      (void)delta, (void)theta;
      tl.diss_rolling += pv.dash_r;
      if (!(w2 > 0)) return m;
      const double wm = std::sqrt(w2), mag = rolling.magnitude(fn, r_eff);
      for (int k = 0; k < S; ++k) {
        m[k] = -mag * wr[k] / wm;
        dash.r[k] = -m[k];
      }
      tl.diss_rolling += 0.5 * dt * mag * wm;
    }
    return m;
  }

  /// A contact ended: the springs it still held leave the books as dissipation: their energy at
  /// the last contact step (overlap pv.delta) plus the work the particles did on them in the
  /// half kick that force still acted on (dt/2 k x_n . v_o, see spring_book).
  void end_springs(double* const* hist, std::size_t q, const Prev& pv, double r_eff, const auto& tang,
                   Tally& tl) const noexcept {
    tl.diss_normal += pv.dash_n;
    tl.diss_tangential += pv.dash_t;
    tl.diss_rolling += pv.dash_r;
    if constexpr (has_tangential<Tangential>) {
      double x2 = 0;
      for (int k = 0; k < D; ++k) x2 += hist[k][q] * hist[k][q];
      if (x2 > 0) {
        const auto law = tangential_law(tang, std::max(pv.delta, 0.0), r_eff);
        tl.diss_tangential += law.energy(x2) + 0.5 * dt * law.k_t * pv.xo_vo;
      }
    }
    if constexpr (rolling_has_spring<Rolling>) {
      double t2 = 0;
      for (int k = D; k < HS; ++k) t2 += hist[k][q] * hist[k][q];
      if (t2 > 0) {
        const double kr = rolling.stiffness(normal.stiffness(std::max(pv.delta, 0.0), r_eff), r_eff);
        tl.diss_rolling += rolling.energy(kr, t2) + 0.5 * dt * kr * pv.tho_wo;
      }
    }
    for (int k = 0; k < H; ++k)
      if (hist[k]) hist[k][q] = 0.0;  // (null: a pair history component this model does not use)
  }

  /// The books' view of the previous step of a contact with history slot q: old normal nn,
  /// overlap delta_old; vlin = v_i - v_partner, ws = r_i w_i + r_j w_j, wrel = w_i - w_j (current).
  [[nodiscard]] Prev prev_of(const double* const* hist, std::size_t q, const Vec<D>& nn, double delta_old,
                             const Vec<D>& vlin, const Spin<D>& ws, const Spin<D>& wrel) const noexcept {
    Prev pv;
    pv.delta = delta_old;
    const double h = 0.5 * dt;
    pv.dash_n = h * hist[HS][q] * dot<D>(nn, vlin);
    Vec<D> vc = vlin;
    if constexpr (has_tangential<Tangential>) {
      const Vec<D> wc = spin_cross<D>(ws, nn);
      for (int k = 0; k < D; ++k) vc[k] += wc[k];
      for (int k = 0; k < D; ++k) {
        pv.xo_vo += hist[k][q] * vc[k];
        pv.dash_t += hist[HS + 1 + k][q] * vc[k];
      }
      pv.dash_t *= h;
    } else {
      (void)ws;
    }
    if constexpr (has_rolling<Rolling>) {
      for (int k = 0; k < S; ++k) {
        if constexpr (rolling_has_spring<Rolling>) pv.tho_wo += hist[D + k][q] * wrel[k];
        pv.dash_r += hist[HS + 1 + D + k][q] * wrel[k];
      }
      pv.dash_r *= h;
    } else {
      (void)wrel;
    }
    return pv;
  }
  /// Pair q (i, j): d = x_j - x_i (image), vlin = v_i - v_j(image); the step before is exact,
  /// x_n = x_{n+1} - dt v_{n+1/2}.
  [[nodiscard]] Prev pair_prev(std::size_t q, std::size_t i, std::size_t j, const Vec<D>& d, const Vec<D>& vlin,
                               double rs) const noexcept {
    Vec<D> dn;
    for (int k = 0; k < D; ++k) dn[k] = d[k] + vlin[k] * dt;
    const double dist = std::sqrt(dot<D>(dn, dn));
    Vec<D> nn;
    for (int k = 0; k < D; ++k) nn[k] = dn[k] / dist;
    Spin<D> ws{}, wrel{};
    for (int k = 0; k < S; ++k) {
      ws[k] = p.r[i] * p.w[k][i] + p.r[j] * p.w[k][j];
      wrel[k] = p.w[k][i] - p.w[k][j];
    }
    std::array<const double*, H> h;
    for (int k = 0; k < H; ++k) h[k] = nl.uses_history(k) ? nl.history[k].data() : nullptr;
    return prev_of(h.data(), q, nn, rs - dist, vlin, ws, wrel);
  }
  /// Particle i on a (fixed) wall, normal nv into the wall, approach speed vn.
  [[nodiscard]] Prev wall_prev(const double* const* hist, std::size_t i, const Vec<D>& nv, double delta,
                               double vn) const noexcept {
    Vec<D> vlin;
    for (int k = 0; k < D; ++k) vlin[k] = p.v[k][i];
    Spin<D> ws{}, wrel{};
    for (int k = 0; k < S; ++k) {
      ws[k] = p.r[i] * p.w[k][i];
      wrel[k] = p.w[k][i];
    }
    return prev_of(hist, i, nv, delta - vn * dt, vlin, ws, wrel);
  }

  /// The pairs [q0, q1): a cheap distance filter first (raw pointers hoisted out of the loop),
  /// pair_force only for the pairs that touch, touched at the last step, or are within the
  /// cohesion reach. The filter is conservative (a relative margin of 1e-9 on the squared
  /// reach): pair_force makes the exact decision with the same arithmetic as before, so the
  /// results are those of calling pair_force on every pair. Under Lees-Edwards every pair goes
  /// to pair_force (the image shift there).
  void pair_range(std::size_t q0, std::size_t q1, const Sink& out, Tally& tl) noexcept {
    if (dom.sheared()) {
      for (std::size_t q = q0; q < q1; ++q) pair_force(q, out, tl);
      return;
    }
    const std::uint32_t* __restrict fi = nl.first.data();
    const std::uint32_t* __restrict se = nl.second.data();
    const std::uint8_t* __restrict touch = nl.touching.data();
    const double* __restrict r = p.r.data();
    std::array<const double*, D> x;
    std::array<double, D> len{}, half{};
    for (int k = 0; k < D; ++k) {
      x[k] = p.x[k].data();
      if (dom.periodic[k]) {
        len[k] = dom.length(k);
        half[k] = 0.5 * len[k];
      }
    }
    double extra = 0;  // beyond contact: the cohesion reach
    if constexpr (has_cohesion<Cohesion>) extra = cohesion.s_cut;
    constexpr double margin = 1.0 + 1e-9;
    for (std::size_t q = q0; q < q1; ++q) {
      const std::size_t i = fi[q], j = se[q];
      double d2 = 0;
      for (int k = 0; k < D; ++k) {
        double dk = x[k][j] - x[k][i];
        // periodic axes: the minimum image as Domain::minimum_image (open axes: len = 0, none)
        if (len[k] > 0) dk = dk > half[k] ? dk - len[k] : (dk < -half[k] ? dk + len[k] : dk);
        d2 += dk * dk;
      }
      const double reach = r[i] + r[j] + extra;
      if (touch[q] || d2 < reach * reach * margin) pair_force(q, out, tl);
    }
  }

  void pair_force(std::size_t q, const Sink& out, Tally& tl) noexcept {
    const std::size_t i = nl.first[q], j = nl.second[q];
    Vec<D> d;
    for (int k = 0; k < D; ++k) d[k] = p.x[k][j] - p.x[k][i];
    const int s_le = dom.minimum_image(d);  // Lees-Edwards image of j (0 without shear)
    const double d2 = dot<D>(d, d), rs = p.r[i] + p.r[j];
    if (d2 >= rs * rs) {
      if (nl.touching[q]) {
        nl.touching[q] = 0;
        {
          Vec<D> vlin;
          for (int k = 0; k < D; ++k) vlin[k] = p.v[k][i] - p.v[k][j];
          if (s_le != 0) vlin[0] -= s_le * dom.le_velocity();
          std::array<double*, H> h;
          for (int k = 0; k < H; ++k) h[k] = nl.uses_history(k) ? nl.history[k].data() : nullptr;
          end_springs(h.data(), q, pair_prev(q, i, j, d, vlin, rs), p.r[i] * p.r[j] / rs, tangential, tl);
        }
      }
      if constexpr (has_cohesion<Cohesion>) {
        const double reach = rs + cohesion.s_cut;
        if (d2 < reach * reach) {
          const double dist = std::sqrt(d2), r_eff = p.r[i] * p.r[j] / rs;
          const double fc = cohesion.force(dist - rs, r_eff);
          tl.cohesive += cohesion.energy(dist - rs, r_eff);
          for (int k = 0; k < D; ++k) {
            const double fk = fc * d[k] / dist;
            out.f[k][i] += fk;
            out.f[k][j] -= fk;
          }
          out.mark(i, j);
        }
      }
      return;
    }
    if (!nl.touching[q]) {
      nl.touching[q] = 1;
      ++tl.pair_collisions;
    }
    const double dist = std::sqrt(d2);
    Vec<D> nv;
    for (int k = 0; k < D; ++k) nv[k] = d[k] / dist;
    const double ri = p.r[i], rj = p.r[j];
    const double r_eff = ri * rj / rs, m_eff = p.m[i] * p.m[j] / (p.m[i] + p.m[j]);
    Vec<D> vc;
    for (int k = 0; k < D; ++k) vc[k] = p.v[k][i] - p.v[k][j];
    if (s_le != 0) vc[0] -= s_le * dom.le_velocity();
    const Prev pv = pair_prev(q, i, j, d, vc, rs);
    if constexpr (has_tangential<Tangential>) {
      Spin<D> ws;
      for (int k = 0; k < S; ++k) ws[k] = ri * p.w[k][i] + rj * p.w[k][j];
      const Vec<D> wc = spin_cross<D>(ws, nv);
      for (int k = 0; k < D; ++k) vc[k] += wc[k];
    }
    Vec<D> xi{};
    if constexpr (has_tangential<Tangential>)
      for (int k = 0; k < D; ++k) xi[k] = nl.history[k][q];
    const double delta = rs - dist;
    Dash dash;
    ContactOut c = contact_force(nv, delta, r_eff, m_eff, vc, dashpot, tangential, xi, pv, dash, tl);
    if constexpr (has_cohesion<Cohesion>) {
      const double fc = cohesion.force(-delta, r_eff);
      tl.cohesive += cohesion.energy(-delta, r_eff);
      for (int k = 0; k < D; ++k) c.f[k] += fc * nv[k];
    }
    for (int k = 0; k < D; ++k) {
      out.f[k][i] += c.f[k];
      out.f[k][j] -= c.f[k];
    }
    out.mark(i, j);
    if constexpr (has_tangential<Tangential>) {
      for (int k = 0; k < D; ++k) nl.history[k][q] = xi[k];
      const Spin<D> arm = cross_to_spin<D>(nv, c.ft);
      for (int k = 0; k < S; ++k) {
        out.t[k][i] += ri * arm[k];
        out.t[k][j] += rj * arm[k];
      }
    }
    if constexpr (has_rolling<Rolling>) {
      Spin<D> th{};
      if constexpr (rolling_has_spring<Rolling>)
        for (int k = 0; k < S; ++k) th[k] = nl.history[D + k][q];
      const Spin<D> m = rolling_torque(i, j, nv, delta, c.fn, r_eff, th, pv, dash, tl);
      for (int k = 0; k < S; ++k) {
        out.t[k][i] += m[k];
        out.t[k][j] -= m[k];
      }
      if constexpr (rolling_has_spring<Rolling>)
        for (int k = 0; k < S; ++k) nl.history[D + k][q] = th[k];
    }
    store_dash(nl.history, q, dash);
  }

  template <class Hist>
  static void store_dash(Hist& hist, std::size_t q, const Dash& dash) noexcept {
    hist[HS][q] = dash.n;
    if constexpr (has_tangential<Tangential>)
      for (int k = 0; k < D; ++k) hist[HS + 1 + k][q] = dash.t[k];
    if constexpr (has_rolling<Rolling>)
      for (int k = 0; k < S; ++k) hist[HS + 1 + D + k][q] = dash.r[k];
  }

  /// Walls act on particles [lo, hi) (each particle's wall contacts belong to one thread).
  void wall_forces(std::size_t lo, std::size_t hi, Tally& tl) noexcept {
    for (std::size_t w = 0; w < dom.walls.size(); ++w) {
      const auto& wall = dom.walls[w];
      const auto& tang = [&]() -> const Tangential& {
        if constexpr (has_tangential<Tangential>) return wall_tangential[w];
        else return tangential;
      }();
      std::array<double*, H> hist;
      for (int k = 0; k < H; ++k) hist[k] = wall_hist_[w][k].data();
      for (std::size_t i = lo; i < hi; ++i) {
        double dist = 0;
        for (int k = 0; k < D; ++k) dist += (p.x[k][i] - wall.point[k]) * wall.normal[k];
        const double delta = p.r[i] - dist;
        if (delta <= 0) {
          if (wall_touch_[w][i]) {
            wall_touch_[w][i] = 0;
            {
              double vn = 0;  // approach speed towards the wall
              Vec<D> nv;
              for (int k = 0; k < D; ++k) {
                vn -= p.v[k][i] * wall.normal[k];
                nv[k] = -wall.normal[k];
              }
              end_springs(hist.data(), i, wall_prev(hist.data(), i, nv, delta, vn), p.r[i], tang, tl);
            }
          }
          if constexpr (has_cohesion<Cohesion>) {
            if (-delta < cohesion.s_cut) {
              const double fc = cohesion.force(-delta, p.r[i]);
              tl.cohesive += cohesion.energy(-delta, p.r[i]);
              for (int k = 0; k < D; ++k) {
                p.f[k][i] -= fc * wall.normal[k];
                tl.wall_load[w][k] += fc * wall.normal[k];
              }
            }
          }
          continue;
        }
        if (!wall_touch_[w][i]) {
          wall_touch_[w][i] = 1;
          ++tl.wall_collisions;
        }
        Vec<D> nv, vc;
        for (int k = 0; k < D; ++k) {
          nv[k] = -wall.normal[k];
          vc[k] = p.v[k][i];
        }
        const Prev pv = wall_prev(hist.data(), i, nv, delta, dot<D>(vc, nv));
        if constexpr (has_tangential<Tangential>) {
          Spin<D> ws;
          for (int k = 0; k < S; ++k) ws[k] = p.r[i] * p.w[k][i];
          const Vec<D> wc = spin_cross<D>(ws, nv);
          for (int k = 0; k < D; ++k) vc[k] += wc[k];
        }
        Vec<D> xi{};
        if constexpr (has_tangential<Tangential>)
          for (int k = 0; k < D; ++k) xi[k] = hist[k][i];
        Dash dash;
        ContactOut c = contact_force(nv, delta, p.r[i], p.m[i], vc, wall_dashpot[w], tang, xi, pv, dash, tl);
        if constexpr (has_cohesion<Cohesion>) {
          const double fc = cohesion.force(-delta, p.r[i]);
          tl.cohesive += cohesion.energy(-delta, p.r[i]);
          for (int k = 0; k < D; ++k) c.f[k] += fc * nv[k];
        }
        for (int k = 0; k < D; ++k) {
          p.f[k][i] += c.f[k];
          tl.wall_load[w][k] -= c.f[k];
        }
        if constexpr (has_tangential<Tangential>) {
          for (int k = 0; k < D; ++k) hist[k][i] = xi[k];
          const Spin<D> arm = cross_to_spin<D>(nv, c.ft);
          for (int k = 0; k < S; ++k) p.t[k][i] += p.r[i] * arm[k];
        }
        if constexpr (has_rolling<Rolling>) {
          Spin<D> th{};
          if constexpr (rolling_has_spring<Rolling>)
            for (int k = 0; k < S; ++k) th[k] = hist[D + k][i];
          const Spin<D> m = rolling_torque(i, std::size_t(-1), nv, delta, c.fn, p.r[i], th, pv, dash, tl);
          for (int k = 0; k < S; ++k) p.t[k][i] += m[k];
          if constexpr (rolling_has_spring<Rolling>)
            for (int k = 0; k < S; ++k) hist[D + k][i] = th[k];
        }
        store_dash(hist, i, dash);
      }
    }
  }

  /// Forces, torques and books at the current positions; then, when kick_h != 0 and there is
  /// no body force, the closing half kick (fused into the same pass over the particles).
  /// forces_reset: p.f = m g and p.t = 0 are already set (step() does it in its first pass).
  /// Threads: thread t owns particles [n t/T, n (t+1)/T) and pairs [P t/T, P (t+1)/T); pair
  /// forces of threads >= 1 go to private buffers added after the pair loop, over the particles
  /// they wrote (a list kept by the pair loop) or, when that list is long, over all of them. The
  /// contact history of a pair (or of a particle's wall contact) is read and written by one thread only.
  void compute_forces(double kick_h = 0.0, bool forces_reset = false) {
    const double t0 = profile ? now() : 0.0;
    const std::size_t n = p.size(), np = nl.first.size();
    const int nt = team();
    tallies_.resize(std::size_t(nt));
    for (auto& t : tallies_) {
      auto wl = std::move(t.wall_load);
      t = Tally{};
      t.wall_load = std::move(wl);
      t.wall_load.assign(dom.walls.size(), Vec<D>{});
    }
    if (buf_.size() < std::size_t(nt)) buf_.resize(std::size_t(nt));
    if (touched_.size() < std::size_t(nt)) touched_.resize(std::size_t(nt));
    for (int t = 1; t < nt; ++t)
      for (int k = 0; k < (spins ? D + S : D); ++k)
        if (buf_[std::size_t(t)][std::size_t(k)].size() != n) buf_[std::size_t(t)][std::size_t(k)].assign(n, 0.0);
    const bool fuse_kick = kick_h != 0.0 && !body_force;
    if (profile && phase_times.thread_cpu.size() < std::size_t(nt)) phase_times.thread_cpu.resize(std::size_t(nt));
    on_team(nt, [&](int t, int team_n) {
      double c0 = profile ? thread_cpu_now() : 0.0;
      const std::size_t lo = split(n, t, team_n), hi = split(n, t + 1, team_n);
      if (!forces_reset) reset_forces(lo, hi);
      Sink out;
      for (int k = 0; k < D; ++k) out.f[k] = t == 0 ? p.f[k].data() : buf_[std::size_t(t)][std::size_t(k)].data();
      if constexpr (spins)
        for (int k = 0; k < S; ++k) out.t[k] = t == 0 ? p.t[k].data() : buf_[std::size_t(t)][std::size_t(D + k)].data();
      if (t > 0) {
        out.touched = &touched_[std::size_t(t)];
        out.touched->clear();
      }
      Tally& tl = tallies_[std::size_t(t)];
#ifdef _OPENMP
      if (team_n > 1 && !forces_reset) {
#pragma omp barrier
      }
#endif
      pair_range(split(np, t, team_n), split(np, t + 1, team_n), out, tl);
      if (profile) {
        add_cpu(t, 1, c0);
        c0 = thread_cpu_now();
      }
      if (team_n > 1) {
#ifdef _OPENMP
#pragma omp barrier
#endif
        if (profile) c0 = thread_cpu_now();
        for (int s = 1; s < team_n; ++s) {
          auto& b = buf_[std::size_t(s)];
          const auto& list = touched_[std::size_t(s)];
          for (int k = 0; k < (spins ? D + S : D); ++k) {
            double* __restrict dst = k < D ? p.f[k].data() : p.t[k - D].data();
            double* __restrict src = b[std::size_t(k)].data();
            if (list.size() < n / 2) {
              // sparse: the entries thread s wrote (a particle listed twice adds 0 the second time)
              for (const std::uint32_t i : list)
                if (i >= lo && i < hi) {
                  dst[i] += src[i];
                  src[i] = 0.0;
                }
            } else {
              for (std::size_t i = lo; i < hi; ++i) {
                dst[i] += src[i];
                src[i] = 0.0;
              }
            }
          }
        }
      }
      if (!dom.walls.empty()) wall_forces(lo, hi, tl);
      if (fuse_kick) kick_range(kick_h, lo, hi);
      if (profile) add_cpu(t, 2, c0);
    });
    const double t1 = profile ? now() : 0.0;
    double elastic = 0, cohesive = 0;
    wall_load.assign(dom.walls.size(), Vec<D>{});
    for (const auto& tl : tallies_) {
      elastic += tl.elastic;
      cohesive += tl.cohesive;
      books.diss_normal += tl.diss_normal;
      books.diss_tangential += tl.diss_tangential;
      books.diss_sliding += tl.diss_sliding;
      books.diss_rolling += tl.diss_rolling;
      books.work_stiffness += tl.work_stiffness;
      pair_collisions += tl.pair_collisions;
      wall_collisions += tl.wall_collisions;
      for (std::size_t w = 0; w < wall_load.size(); ++w)
        for (int k = 0; k < D; ++k) wall_load[w][k] += tl.wall_load[w][k];
    }
    books.elastic = elastic;
    books.cohesive = cohesive;
    if (body_force) books.work_external += body_force(p, time) * dt;
    if (kick_h != 0.0 && !fuse_kick) on_team(nt, [&](int t, int team_n) { kick_range(kick_h, split(n, t, team_n), split(n, t + 1, team_n)); });
    if (profile) {
      phase_times.forces += t1 - t0;
      phase_times.books += now() - t1;
    }
  }
};

}  // namespace ktgf::solver::dem
