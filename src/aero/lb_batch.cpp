// Batched Leishman-Beddoes step (leishman_beddoes.md section 2: 2b shed wake, 2c impulsive, 2d
// trailing-edge separation, 2e leading-edge vortex): lb_step of leishman_beddoes.cpp written over
// vectors of elements. Every branch of lb_step is a select here, every table lookup a gather (a
// broadcast when the whole block is in one Mach segment), and every floating-point operation is the
// same operation in the same order, so each lane gives lb_step's bits.
// Keep the kernel parallel to lb_step (same names, same comments): a change there is mirrored here.
//
// One kernel source, two instantiations: 4-wide (AVX2, run-time selected) and 2-wide (SSE2, every
// x86-64). No FMA on purpose: lb_step in the default SSE2 build has none, and contracting here would
// move the results off it by rounding and could flip the step's discrete events (vortex start, sigma1).
#include "rotorsim/aero/lb_batch.hpp"

#include "rotorsim/aero/fast_math.hpp"
#include "lb_limits.hpp"

#include "rotorsim/math/lanes.hpp"
#include "rotorsim/math/units.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

// The vector types never cross a function boundary (every helper is always_inline, the two kernels
// take pointers), so GCC's notes on the ABI of 32-byte vector arguments do not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

#define LB_INLINE inline __attribute__((always_inline))

namespace rotorsim::aero {

using math::kPi;
using math::kTwoPi;

namespace {

using detail::kCutoutBlendRad;
using detail::kMaxEffectiveRad;
using detail::kMaxMach;

typedef double v2d __attribute__((vector_size(16)));
typedef double v4d __attribute__((vector_size(32)));
typedef std::int64_t v2i __attribute__((vector_size(16)));
typedef std::int64_t v4i __attribute__((vector_size(32)));
typedef std::uint64_t v2u __attribute__((vector_size(16)));
typedef std::uint64_t v4u __attribute__((vector_size(32)));

template <class V>
struct Lanes;
template <>
struct Lanes<v2d> {
  using I = v2i;
  using U = v2u;
  static constexpr int W = 2;
};
template <>
struct Lanes<v4d> {
  using I = v4i;
  using U = v4u;
  static constexpr int W = 4;
};
template <class V>
using MaskOf = typename Lanes<V>::I;

// Lane l of a vector, read and written.
template <class V>
LB_INLINE auto lane(const V& v, int l) {
  return v[l];
}
template <class V, class X>
LB_INLINE void set_lane(V& v, int l, X x) {
  v[l] = x;
}

// ---- lane helpers: each one the exact lane-wise counterpart of the scalar expression it names ----

template <class V>
LB_INLINE V splat(double x) {
  if constexpr (Lanes<V>::W == 2) return V{x, x};
  else return V{x, x, x, x};
}
template <class I>
LB_INLINE I splat_i(std::int64_t x) {
  if constexpr (sizeof(I) == 16) return I{x, x};
  else return I{x, x, x, x};
}
template <class V>
LB_INLINE V load(const double* p) {
  return math::load_lanes<V>(p);
}
template <class V>
LB_INLINE void store(double* p, V v) {
  math::store_lanes<V>(p, v);
}
// m ? a : b lane by lane (m all ones or all zeros).
template <class V, class I>
LB_INLINE V sel(I m, V a, V b) {
  return m ? a : b;  // GCC's vector select: a blend (vblendvpd) under AVX, and/andnot/or under SSE2
}
template <class V>
LB_INLINE V sel(MaskOf<V> m, double a, V b) {
  return sel(m, splat<V>(a), b);
}
template <class V>
LB_INLINE V sel(MaskOf<V> m, V a, double b) {
  return sel(m, a, splat<V>(b));
}
template <class I>
LB_INLINE bool any(I m) {
  std::int64_t r = 0;
  for (int l = 0; l < static_cast<int>(sizeof(I) / 8); ++l) r |= lane(m, l);
  return r != 0;
}
// Every lane the same (a block in one table cell or segment).
template <class I>
LB_INLINE bool all_set(I m) {
  std::int64_t r = -1;
  for (int l = 0; l < static_cast<int>(sizeof(I) / 8); ++l) r &= lane(m, l);
  return r == -1;
}
template <class I>
LB_INLINE bool all_equal(I m) {
  std::int64_t r = 0;
  for (int l = 1; l < static_cast<int>(sizeof(I) / 8); ++l) r |= lane(m, l) ^ lane(m, 0);
  return r == 0;
}
// The x86 MINPD / MAXPD instructions: min_pd(x, y) = x < y ? x : y and max_pd(x, y) = x > y ? x : y,
// lane by lane, exactly (NaN and signed-zero cases included): one instruction instead of a compare and
// a blend.
LB_INLINE v2d min_pd(v2d x, v2d y) { return __builtin_ia32_minpd(x, y); }
LB_INLINE v2d max_pd(v2d x, v2d y) { return __builtin_ia32_maxpd(x, y); }
// 4-wide: the VEX instruction by inline assembly (only ever inlined into the AVX2 kernel; the AVX
// builtins are not available to these target-neutral helpers).
LB_INLINE v4d min_pd(v4d x, v4d y) {
  v4d r;
  asm("vminpd %2, %1, %0" : "=x"(r) : "x"(x), "x"(y));
  return r;
}
LB_INLINE v4d max_pd(v4d x, v4d y) {
  v4d r;
  asm("vmaxpd %2, %1, %0" : "=x"(r) : "x"(x), "x"(y));
  return r;
}
// std::max(a, b) = a < b ? b : a = max_pd(b, a); std::min(a, b) = b < a ? b : a = min_pd(b, a);
// std::clamp(v, lo, hi) = v < lo ? lo : (hi < v ? hi : v) = max_pd(lo, min_pd(hi, v)) for lo < hi
// (where v < lo, min_pd(hi, v) is v itself).
template <class V>
LB_INLINE V vmax(V a, double b) {
  return max_pd(splat<V>(b), a);
}
template <class V>
LB_INLINE V vmin(V a, double b) {
  return min_pd(splat<V>(b), a);
}
template <class V>
LB_INLINE V vmin(V a, V b) {
  return min_pd(b, a);
}
template <class V>
LB_INLINE V vclamp(V v, double lo, double hi) {
  return max_pd(splat<V>(lo), min_pd(splat<V>(hi), v));
}
template <class V>
LB_INLINE V vabs(V a) {  // std::abs: clears the sign bit
  return std::bit_cast<V>(std::bit_cast<MaskOf<V>>(a) & splat_i<MaskOf<V>>(0x7fffffffffffffff));
}
// Correctly rounded square root (sqrtpd, like std::sqrt), two lanes at a time.
template <class V>
LB_INLINE V vsqrt(V x) {
  if constexpr (Lanes<V>::W == 2) {
    return __builtin_ia32_sqrtpd(x);
  } else {
    const v2d lo = __builtin_ia32_sqrtpd(__builtin_shufflevector(x, x, 0, 1));
    const v2d hi = __builtin_ia32_sqrtpd(__builtin_shufflevector(x, x, 2, 3));
    return __builtin_shufflevector(lo, hi, 0, 1, 2, 3);
  }
}
template <class V, class I, class T>
LB_INLINE V gather(const T* base, I idx) {
  if constexpr (Lanes<V>::W == 2) return V{double(base[idx[0]]), double(base[idx[1]])};
  else return V{double(base[idx[0]]), double(base[idx[1]]), double(base[idx[2]]), double(base[idx[3]])};
}
// Four consecutive doubles at base + idx of each lane, transposed: field j of every lane in [j]
// (one load per lane and a 4 x 4 transpose instead of four gathers).
template <class V, class I>
LB_INLINE std::array<V, 4> gather4(const double* base, I idx) {
  if constexpr (Lanes<V>::W == 2) {
    const v2d a0 = load<v2d>(base + idx[0]), b0 = load<v2d>(base + idx[0] + 2);
    const v2d a1 = load<v2d>(base + idx[1]), b1 = load<v2d>(base + idx[1] + 2);
    return {__builtin_shufflevector(a0, a1, 0, 2), __builtin_shufflevector(a0, a1, 1, 3),
            __builtin_shufflevector(b0, b1, 0, 2), __builtin_shufflevector(b0, b1, 1, 3)};
  } else {
    // Halves paired by 128-bit inserts, then in-lane unpacks: no cross-lane permute (vperm2f128 is
    // 8 micro-ops on Zen 1).
    const double *p0 = base + idx[0], *p1 = base + idx[1], *p2 = base + idx[2], *p3 = base + idx[3];
    const v4d lo02 = __builtin_shufflevector(load<v2d>(p0), load<v2d>(p2), 0, 1, 2, 3);
    const v4d lo13 = __builtin_shufflevector(load<v2d>(p1), load<v2d>(p3), 0, 1, 2, 3);
    const v4d hi02 = __builtin_shufflevector(load<v2d>(p0 + 2), load<v2d>(p2 + 2), 0, 1, 2, 3);
    const v4d hi13 = __builtin_shufflevector(load<v2d>(p1 + 2), load<v2d>(p3 + 2), 0, 1, 2, 3);
    return {__builtin_shufflevector(lo02, lo13, 0, 4, 2, 6), __builtin_shufflevector(lo02, lo13, 1, 5, 3, 7),
            __builtin_shufflevector(hi02, hi13, 0, 4, 2, 6), __builtin_shufflevector(hi02, hi13, 1, 5, 3, 7)};
  }
}
// static_cast<size_t>(y) for 0 <= y < 2^52 (truncation = floor there): round to nearest by the 2^52
// shift, step down where that rounded up, and read the integer from the mantissa.
template <class V>
LB_INLINE MaskOf<V> trunc_nonneg(V y) {
  constexpr double k2p52 = 4503599627370496.0;
  const V r = (y + k2p52) - k2p52;
  const V fl = sel(r > y, r - 1.0, r);
  return std::bit_cast<MaskOf<V>>(fl + k2p52) - std::bit_cast<std::int64_t>(k2p52);
}

// wrap_pi: lanes outside [-pi, pi) (rare: reversed flow past +-pi) take the scalar function itself.
template <class V>
LB_INLINE V wrap_pi_v(V a) {
  if (any((a < -kPi) | (a >= kPi)))
    for (int l = 0; l < Lanes<V>::W; ++l) set_lane(a, l, wrap_pi(lane(a, l)));
  return a;
}

template <class V>
struct BracketV {
  MaskOf<V> i;
  V t;
};

// The bracket of cell k's record: lb_step's `i = cell[k]; while (i + 2 < size && x[i + 1] <= a) ++i;
// t = (a - x[i]) / dx[i]` with the first step a select (cells are no wider than the node spacing, so
// one step is enough unless the cell count was capped) and any further step, lane by lane, by the loop.
// kShared: the lanes are often in one cell (Mach: cells of ~0.05 against a block's spread of ~0.02),
// then the record is broadcast instead of gathered.
template <class V, bool kShared = false>
LB_INLINE BracketV<V> cell_bracket(const detail::FlatGrid& g, MaskOf<V> k, V a) {
  using I = MaskOf<V>;
  const I at = k * static_cast<std::int64_t>(detail::FlatGrid::kRecord);
  std::array<V, 4> r0, r1;
  if (kShared && all_equal(at)) {
    const double* r = g.rec.data() + lane(at, 0);
    r0 = {splat<V>(r[0]), splat<V>(r[1]), splat<V>(r[2]), splat<V>(r[3])};
    r1 = {splat<V>(r[4]), splat<V>(r[5]), splat<V>(r[6]), splat<V>(r[7])};
  } else {
    r0 = gather4<V>(g.rec.data(), at);
    r1 = gather4<V>(g.rec.data() + 4, at);
  }
  const I step = r1[0] <= a;                       // x_step[i + 1] <= a
  I i = std::bit_cast<I>(r1[2]) - step;            // the mask is -1 where it steps
  V x = sel(step, r0[2], r0[0]), inv_dx = sel(step, r0[3], r0[1]);
  if (any(step & (r1[1] <= a))) {  // a second step (capped cell count, or rounding at a cell edge): rare
    for (int l = 0; l < Lanes<V>::W; ++l) {
      std::size_t j = static_cast<std::size_t>(lane(i, l));
      while (g.x_step[j + 1] <= lane(a, l)) ++j;
      set_lane(i, l, static_cast<std::int64_t>(j));
      set_lane(x, l, g.x[j]);
      set_lane(inv_dx, l, g.inv_dx[j]);
    }
  }
  return {i, (a - x) * inv_dx};
}

// AlphaGrid::bracket for alpha in [-pi/2, pi/2] (or NaN): there the wrap and the cell clamps of
// alpha_bracket change nothing, so they are left out (the static point's alpha_E is clamped so).
template <class V>
LB_INLINE BracketV<V> alpha_bracket_half(const detail::FlatGrid& g, V a) {
  const double front = g.x.front();
  a = sel(~(a >= front), front, a);  // NaN lands on the first node, as in alpha_bracket
  const BracketV<V> b = cell_bracket(g, trunc_nonneg((a + math::kPi) * g.inv_h), a);
  return {b.i, vmin(b.t, 1.0)};
}

// AlphaGrid::bracket.
template <class V>
LB_INLINE BracketV<V> alpha_bracket(const detail::FlatGrid& g, V alpha) {
  V a = wrap_pi_v(alpha);
  const double front = g.x.front();
  a = sel(~(a >= front), front, a);  // rounding of the wrap (and NaN) land on the first node
  const double last_cell = static_cast<double>(g.cell.size() - 1);
  V y = (a + math::kPi) * g.inv_h;
  y = sel(y > last_cell, last_cell, sel(y < 0.0, 0.0, y));  // k >= size: size - 1 (and a cast's 0 below 0)
  const BracketV<V> b = cell_bracket(g, trunc_nonneg(y), a);
  return {b.i, vmin(b.t, 1.0)};
}

// ClampedGrid::bracket.
template <class V>
LB_INLINE BracketV<V> clamped_bracket(const detail::FlatGrid& g, V v) {
  using I = MaskOf<V>;
  const double front = g.x.front(), back = g.x.back();
  const I lo = ~(v > front), hi = v >= back;
  const V vm = sel(lo | hi, front, v);
  const double last_cell = static_cast<double>(g.cell.size() - 1);
  V y = (vm - front) * g.inv_h;
  y = sel(y > last_cell, last_cell, y);
  const BracketV<V> b = cell_bracket<V, true>(g, trunc_nonneg(y), vm);
  const V t = vmin(b.t, 1.0);
  const I last = splat_i<I>(static_cast<std::int64_t>(g.x.size() - 2));
  return {(b.i & ~(lo | hi)) | (last & hi), sel(lo, 0.0, sel(hi, 1.0, t))};
}

// detail::exp_neg, one lane per element (the same template as lb_step's).
template <class V>
LB_INLINE V exp_neg_v(V x) {
  return detail::exp_neg_clamped<V, MaskOf<V>, typename Lanes<V>::U>(min_pd(x, splat<V>(700.0)));  // x < 700 ? x : 700
}

// detail::sin_pi_unit and detail::sin_cos, one lane per element (the same templates as lb_step's).
template <class V>
LB_INLINE V sin_pi_unit_v(V u) {
  return detail::sin_pi_unit_any(u);
}
template <class V>
LB_INLINE void sin_cos_v(V x, V& sin_x, V& cos_x) {
  detail::sin_cos_any<V, MaskOf<V>>(x, sin_x, cos_x);
}

// lag_of(x, E).w
template <class V>
LB_INLINE V lag_w(V x, V E) {
  return sel(x > 1e-6, (1.0 - E) / x, 1.0 - 0.5 * x);
}

// lag_w_inv(x, inv_x, E)
template <class V>
LB_INLINE V lag_w_inv(V x, V inv_x, V E) {
  return sel(x > 1e-6, (1.0 - E) * inv_x, 1.0 - 0.5 * x);
}

// kirchhoff(sqrt_f)
template <class V>
LB_INLINE V kirchhoff_v(V sqrt_f) {
  const V r = 1.0 + sqrt_f;
  return 0.25 * r * r;
}

// ---- the step ----

// lerp_segment: the fields of LbMachPoint the step reads.
// 2-wide (SSE2): each field is re-derived where it is used, a + t d (the same operations as computing it
// once), instead of 12 vectors live, and spilled, across the whole block (Zen 1 bench: 176 -> 162
// ns/element, on top of run's single call site).
// `rec` is the segment record with every double repeated 4 times (segments_wide) when the block is in
// one segment (the usual case), else a scratch holding each lane's own at and delta: a vector load
// either way, no branch at the uses.
// 4-wide (AVX2): the fields are computed once, at the start. Re-deriving them (all, or only the late
// ones) measured 2-6 ns/element slower: on Zen 1 every 256-bit load, multiply and add is two
// micro-ops, and the FP pipes, not only the store port, are the limit there.
template <class V>
struct Params {
  static constexpr bool kLazy = Lanes<V>::W == 2;
  const double* rec;  // kLazy: field j at rec + 4 j, its delta at rec + 4 (j + 12)
  V t;
  std::array<V, 12> v;  // !kLazy: the fields
  LB_INLINE V get(int j) const {
    if constexpr (kLazy) return load<V>(rec + 4 * j) + t * load<V>(rec + 4 * (j + 12));
    else return v[j];
  }
  LB_INLINE V cn_alpha_per_rad() const { return get(0); }
  LB_INLINE V alpha0_rad() const { return get(1); }
  LB_INLINE V cn1() const { return get(2); }
  LB_INLINE V cn2() const { return get(3); }
  LB_INLINE V Tp() const { return get(4); }
  LB_INLINE V Tf() const { return get(5); }
  LB_INLINE V Tv() const { return get(6); }
  LB_INLINE V Tvl() const { return get(7); }
  LB_INLINE V eta() const { return get(8); }
  LB_INLINE V K0() const { return get(9); }
  LB_INLINE V K1() const { return get(10); }
  LB_INLINE V K2() const { return get(11); }
};

template <class V>
LB_INLINE V moment_arm_v(const Params<V>& p, V f) {
  return p.K0() + p.K1() * (1.0 - f) + p.K2() * sin_pi_unit_v(f * f);
}

// scratch: 24 x 4 doubles, written when the lanes are in different segments (2-wide only).
template <class V>
LB_INLINE Params<V> lerp_segment_v(const LbBatch::Context& c, const BracketV<V>& b, double* scratch) {
  const MaskOf<V> k = b.i * static_cast<std::int64_t>(LbBatch::kSegmentStride);
  const double* s = c.segments;
  const V t = b.t;
  if constexpr (Params<V>::kLazy) {
    if (all_equal(k)) return {c.segments_wide + 4 * lane(k, 0), t, {}};  // one segment for the whole block
    for (int j = 0; j < 24; j += 4) {
      const std::array<V, 4> a = gather4<V>(s + j, k);
      for (int f = 0; f < 4; ++f) store(scratch + 4 * (j + f), a[f]);
    }
    return {scratch, t, {}};
  } else {
    if (all_equal(k)) {  // one segment for the whole block (adjacent elements, the usual case): broadcasts
      const double* g = s + lane(k, 0);
      return {nullptr, t,
              {g[0] + t * g[12], g[1] + t * g[13], g[2] + t * g[14],  g[3] + t * g[15],
               g[4] + t * g[16], g[5] + t * g[17], g[6] + t * g[18],  g[7] + t * g[19],
               g[8] + t * g[20], g[9] + t * g[21], g[10] + t * g[22], g[11] + t * g[23]}};
    }
    const std::array<V, 4> a0 = gather4<V>(s, k), a1 = gather4<V>(s + 4, k), a2 = gather4<V>(s + 8, k);
    const std::array<V, 4> d0 = gather4<V>(s + 12, k), d1 = gather4<V>(s + 16, k), d2 = gather4<V>(s + 20, k);
    return {nullptr, t,
            {a0[0] + t * d0[0], a0[1] + t * d0[1], a0[2] + t * d0[2], a0[3] + t * d0[3],
             a1[0] + t * d1[0], a1[1] + t * d1[1], a1[2] + t * d1[2], a1[3] + t * d1[3],
             a2[0] + t * d2[0], a2[1] + t * d2[1], a2[2] + t * d2[2], a2[3] + t * d2[3]}};
  }
}

// W elements: inputs and outputs at these pointers (W values each), state rows at `s` (stride n_pad).
struct BlockIn {
  const double *alpha_rad, *pitch_rate_rad_s, *mach, *speed_m_s, *chord_m;
};
struct BlockOut {
  double *cn, *cc, *cm, *cl, *cd, *cn_circulatory, *cn_impulsive;
};

// State rows (LbState field order).
enum Row { kAlpha, kAlpha34, kQ, kX1, kX2, kIAlpha, kIQ, kIMq, kK3q, kCnP, kDP, kFPrime, kDF, kFpp, kCV, kCnV, kTauV };

template <class V>
LB_INLINE V get_row(double* s, std::size_t n_pad, Row r) {
  return load<V>(s + static_cast<std::size_t>(r) * n_pad);
}
template <class V>
LB_INLINE void put_row(double* s, std::size_t n_pad, Row r, V v) {
  store(s + static_cast<std::size_t>(r) * n_pad, v);
}
template <class I>
LB_INLINE I pick(I m, I a, I b) {
  return (a & m) | (b & ~m);
}

template <class V, bool kFull>
LB_INLINE void step_block(const LbBatch::Context& c, double* s, std::size_t n_pad, const BlockIn& in, double dt,
                          const BlockOut& out) {
  using I = MaskOf<V>;
  constexpr int W = Lanes<V>::W;

  const V alpha = load<V>(in.alpha_rad);
  // sin, cos of alpha wrapped first, as lb_step.
  const V alpha_w = wrap_pi_v(alpha);
  V sa, ca;
  sin_cos_v(alpha_w, sa, ca);
  const V speed = load<V>(in.speed_m_s), mach = load<V>(in.mach), chord = load<V>(in.chord_m);
  const V pitch_rate = load<V>(in.pitch_rate_rad_s);

  // flow(): speed-guarded conditions of the step.
  const V Vf = vmax(speed, c.min_speed_m_s);
  // Same speed of sound when the speed is raised to the guard; M = 0 stays incompressible.
  const MaskOf<V> fast = speed >= c.min_speed_m_s;
  V mach_g = mach;
  if (!all_set(fast)) mach_g = sel(fast, mach, sel(speed > 0.0, mach * (Vf / speed), 0.0));  // rare: no division else
  const V M = vmin(mach_g, kMaxMach);
  const V beta2 = 1.0 - M * M;
  const V Mg = vmax(M, 1e-200);
  const V cVM = chord * Vf * Mg;
  const V inv = 1.0 / (cVM * dt);
  const V ds = 2.0 * (dt * Vf) * (dt * Vf * Mg) * inv;  // semichords travelled in the step
  const V c_over_V = chord * (chord * Mg * dt) * inv;
  const V dt_over_TI = (dt * Vf) * (dt * Vf) * inv;
  const V inv_dt = cVM * inv;

  // Unsteady weight: 1 inside the cut-out, 0 beyond it (static table), linear over 5 deg.
  const V w_unsteady = vclamp((c.cutout_rad - vabs(alpha_w)) * (1.0 / kCutoutBlendRad), 0.0, 1.0);

  alignas(32) double seg_scratch[24 * 4];
  const BracketV<V> mb = clamped_bracket(*c.mach, M);  // one Mach bracket for the table and the parameters
  const Params<V> p = lerp_segment_v(c, mb, seg_scratch);
  // condition_alpha
  V a_c = sel(alpha_w > 0.5 * kPi, kPi - alpha_w, sel(alpha_w < -0.5 * kPi, -kPi - alpha_w, alpha_w));
  const V a_g = vclamp(a_c, -c.cutout_rad, c.cutout_rad);
  const V s_alpha = get_row<V>(s, n_pad, kAlpha), s_alpha34 = get_row<V>(s, n_pad, kAlpha34), s_q = get_row<V>(s, n_pad, kQ);
  const V q = pitch_rate * c_over_V;  // q = theta_dot c / U
  const V a34 = a_g + 0.5 * q;        // three-quarter-chord angle (Theodorsen, pivot c/4)
  const V K_a = (a_g - s_alpha) * inv_dt;  // alpha rate, constant within the step
  const V K_q = (q - s_q) * inv_dt;

  // Every exponential factor known before the separation logic (see lb_step).
  const V M2b = M * M * beta2;  // C_Na beta: the incompressible slope in k_alpha, k_q, k_mq (see lb_step)
  const V D_a = (1.0 - M) + 0.5 * p.cn_alpha_per_rad() * M2b * c.AB;
  const V D_q = (1.0 - M) + p.cn_alpha_per_rad() * M2b * c.AB;
  const V D_mq = 15.0 * (1.0 - M) + 1.5 * p.cn_alpha_per_rad() * c.A5 * c.b5 * M2b;  // k_mq = 7 / D_mq
  const V bds = beta2 * ds;
  const V k_a = 1.0 / D_a, k_q = 1.0 / D_q, k_mq = 7.0 / D_mq;
  const V inv_bds = 1.0 / bds;
  // 1/dS = (c/V) (1/dt) / 2 (no division): the weights of D_p, the vortex and the boundary-layer lag.
  const V inv_ds = 0.5 * c_over_V * inv_dt;
  const V xs0 = c.b1 * bds, xs1 = c.b2 * bds, xs2 = c.b5 * bds;
  const V xs3 = dt_over_TI * D_a * (4.0 / 3.0), xs4 = dt_over_TI * D_q * (4.0 / 3.0);
  const V xs5 = dt_over_TI * D_mq * D_mq * (1.0 / 49.0);
  const V es0 = exp_neg_v(xs0), es1 = exp_neg_v(xs1), es2 = exp_neg_v(xs2);
  const V es3 = exp_neg_v(xs3), es4 = exp_neg_v(xs4), es5 = exp_neg_v(xs5);
  // Lag weights (1 - E)/x = (1 - E) (1/x), 1/x = (1/b_i) (1/(beta^2 dS)).
  const V ws0 = lag_w_inv(xs0, c.inv_b1 * inv_bds, es0), ws1 = lag_w_inv(xs1, c.inv_b2 * inv_bds, es1);
  const V ws2 = lag_w_inv(xs2, c.inv_b5 * inv_bds, es2);

  // LB-2b: shed-wake deficiencies X1, X2 (time constants b_i beta^2 per semichord) and C_N^C.
  V x1 = splat<V>(0.0), x2 = splat<V>(0.0);
  if (c.shed_wake_lag) {
    const V da = a34 - s_alpha34;
    x1 = get_row<V>(s, n_pad, kX1) * es0 + c.A1 * da * ws0;
    x2 = get_row<V>(s, n_pad, kX2) * es1 + c.A2 * da * ws1;
  }
  put_row(s, n_pad, kX1, x1);
  put_row(s, n_pad, kX2, x2);
  const V a_e = a34 - p.alpha0_rad() - x1 - x2;
  const V cn_c = p.cn_alpha_per_rad() * a_e;

  // LB-2c: impulsive parts, exact for alpha (and q) linear within the step.
  const V E_a = es3, E_q = es4;
  const V i_alpha = get_row<V>(s, n_pad, kIAlpha) * E_a + (1.0 - E_a) * K_a;
  const V i_q = get_row<V>(s, n_pad, kIQ) * E_q + (1.0 - E_q) * K_q;
  put_row(s, n_pad, kIAlpha, i_alpha);
  put_row(s, n_pad, kIQ, i_q);
  const V cn_ia = 3.0 * k_a * c_over_V * i_alpha;
  const V cn_iq = 0.75 * k_q * c_over_V * i_q;
  const V cn_i = cn_ia + cn_iq;
  // Moments: C_M^I,a = -C_N^I,a/4; C_M^I,q with T = k_mq^2 T_I; C_M^C,q = -(C_Na/16)(q - K'''_q).
  const V E_mq = es5;
  const V i_mq = get_row<V>(s, n_pad, kIMq) * E_mq + (1.0 - E_mq) * K_q;
  put_row(s, n_pad, kIMq, i_mq);
  const V cm_iq = -(7.0 / 12.0) * k_mq * k_mq * c_over_V * i_mq;
  const V cm_ia = -0.25 * cn_ia;
  const V k3q = get_row<V>(s, n_pad, kK3q) * es2 + c.A5 * (q - s_q) * ws2;
  put_row(s, n_pad, kK3q, k3q);
  const V cm_cq = -(p.cn_alpha_per_rad() / 16.0) * (q - k3q);

  put_row(s, n_pad, kAlpha, a_g);
  put_row(s, n_pad, kAlpha34, a34);
  put_row(s, n_pad, kQ, q);

  V cn, cc, cm;
  const V a_x = vclamp(a_e + p.alpha0_rad(), -kMaxEffectiveRad, kMaxEffectiveRad);
  const I row0 = mb.i * static_cast<std::int64_t>(c.n_alpha);  // first node of the lower Mach row
  if constexpr (!kFull) {  // LbMode::AttachedOnly
    const I r0 = mb.i * 2;
    const V cd0_0 = gather<V>(c.rows, r0), cd0_1 = gather<V>(c.rows + 2, r0);
    const V cm0_0 = gather<V>(c.rows + 1, r0), cm0_1 = gather<V>(c.rows + 3, r0);
    const V cd0 = cd0_0 + mb.t * (cd0_1 - cd0_0), cm0 = cm0_0 + mb.t * (cm0_1 - cm0_0);
    // Friction drag cd0 along the flow and the attached suction eta C_N^C alpha_E (L-B 1989, f = 1).
    cn = cn_c + cn_i + cd0 * sa;
    cc = p.eta() * cn_c * a_e - cd0 * ca;
    cm = cm0 + p.K0() * cn_c + cm_cq + cm_ia + cm_iq;
  } else {
    const V quo0 = ds / p.Tp(), quo1 = (0.25 * ds) / p.Tf(), quo2 = ds / p.Tv();
    const V inv_cna = 1.0 / p.cn_alpha_per_rad(), inv_Tvl = 1.0 / p.Tvl();
    // xs[6]: pressure lag; xs[7]: quarter of the boundary-layer lag (raised to the power 4 sigma1);
    // xs[8]: the vortex lag while the vortex is on the chord.
    const V xs6 = quo0, xs7 = quo1, xs8 = quo2;
    const V es6 = exp_neg_v(xs6), es7 = exp_neg_v(xs7);
    const V ws3 = lag_w_inv(xs6, p.Tp() * inv_ds, es6);

    // The static point at alpha_E (lookup_hot: bilinear in the 4-field node records).
    const BracketV<V> ab = alpha_bracket_half(*c.alpha, a_x);  // |a_x| <= pi/2
    const I k00 = (row0 + ab.i) * 4, k10 = k00 + static_cast<std::int64_t>(4 * c.n_alpha);
    const V w00 = (1.0 - mb.t) * (1.0 - ab.t), w01 = (1.0 - mb.t) * ab.t, w10 = mb.t * (1.0 - ab.t), w11 = mb.t * ab.t;
    const std::array<V, 4> n00 = gather4<V>(c.hot, k00), n01 = gather4<V>(c.hot + 4, k00);
    const std::array<V, 4> n10 = gather4<V>(c.hot, k10), n11 = gather4<V>(c.hot + 4, k10);
    const V st_cn = w00 * n00[0] + w01 * n01[0] + w10 * n10[0] + w11 * n11[0];
    const V st_cc = w00 * n00[1] + w01 * n01[1] + w10 * n10[1] + w11 * n11[1];
    const V st_cm = w00 * n00[2] + w01 * n01[2] + w10 * n10[2] + w11 * n11[2];
    const V st_f = w00 * n00[3] + w01 * n01[3] + w10 * n10[3] + w11 * n11[3];
    const V sqrt_fst = vsqrt(st_f);
    const V arm_st = moment_arm_v(p, st_f);
    // LB-2d: leading-edge pressure lag, effective separation angle, boundary-layer lag.
    const V cn_p = cn_c + cn_i;
    const V s_cn_p = get_row<V>(s, n_pad, kCnP), s_d_p = get_row<V>(s, n_pad, kDP);
    const V cn_prime_prev = s_cn_p - s_d_p;
    const V d_p = s_d_p * es6 + (cn_p - s_cn_p) * ws3;
    put_row(s, n_pad, kDP, d_p);
    put_row(s, n_pad, kCnP, cn_p);
    const V cn_prime = cn_p - d_p;
    const V a_f = cn_prime * inv_cna + p.alpha0_rad();
    // lookup_f
    const BracketV<V> fb = alpha_bracket(*c.alpha, a_f);
    const I kf = row0 + fb.i, kf1 = kf + static_cast<std::int64_t>(c.n_alpha);
    const V f_prime = (1.0 - mb.t) * ((1.0 - fb.t) * gather<V>(c.f, kf) + fb.t * gather<V>(c.f + 1, kf)) +
                      mb.t * ((1.0 - fb.t) * gather<V>(c.f, kf1) + fb.t * gather<V>(c.f + 1, kf1));
    const V s_f_prime = get_row<V>(s, n_pad, kFPrime), s_tau = get_row<V>(s, n_pad, kTauV);
    const I lesf = (cn_prime > p.cn1()) | (cn_prime < p.cn2());
    const I away = K_a * (a_g - p.alpha0_rad()) > 0.0;  // moving away from alpha0
    const I separating = f_prime < s_f_prime;
    const I vortex_on_chord = (s_tau > 0.0) & (s_tau <= p.Tvl());
    // T_f = T_f0 / sigma1 (OpenFAST baseline rules, section 2e; [not confirmed] against L-B 1989).
    // sigma1 in quarters: separating 1.75 / 1 / 2, reattaching 0.25 / 0.75 / 0.5.
    const I n7 = splat_i<I>(7), n4 = splat_i<I>(4), n8 = splat_i<I>(8), n1 = splat_i<I>(1), n3 = splat_i<I>(3),
            n2 = splat_i<I>(2);
    const I sigma1_quarters = pick(separating, pick(away, pick(lesf, n7, n4), n8),
                                   pick(vortex_on_chord, n1, pick(away, n3, n2)));
    // Vortex clock. Both events inside a step are located in it (C'_N linear within the step).
    const V tau0 = s_tau;
    const V edge = sel(cn_prime > p.cn1(), p.cn1(), p.cn2());
    const V span = cn_prime - cn_prime_prev;
    const I onset = ~(tau0 > 0.0) & lesf;
    V after = splat<V>(1.0);  // read only in the onset lanes (rare): the division only then
    if (any(onset)) after = sel(span != 0.0, vclamp((cn_prime - edge) / span, 0.0, 1.0), 1.0);
    V tau = sel(tau0 > 0.0, tau0 + ds, sel(lesf, after * ds, tau0));
    // Part of this step with the vortex still on the chord (the rest after it passed the trailing edge).
    const I past = (tau > p.Tvl()) & (ds > 0.0);
    V on_chord = splat<V>(1.0);
    if (any(past)) on_chord = sel(past, vclamp((p.Tvl() - (tau - ds)) / ds, 0.0, 1.0), 1.0);
    // exp(-dS sigma1/T_f) = q^(4 sigma1) with q = exp(-dS/(4 T_f)): products instead of an exponential.
    const V q1 = es7, q2 = q1 * q1, q4 = q2 * q2;
    const V E_f = sel((sigma1_quarters & 1) != 0, q1, 1.0) * sel((sigma1_quarters & 2) != 0, q2, 1.0) *
                  sel((sigma1_quarters & 4) != 0, q4, 1.0) * sel((sigma1_quarters & 8) != 0, q4 * q4, 1.0);
    // The same choice as doubles (exact small integers), for x = xs[7] sigma1_quarters.
    const V sigma1_quarters_d = sel(separating, sel(away, sel(lesf, 7.0, splat<V>(4.0)), 8.0),
                                    sel(vortex_on_chord, 1.0, sel(away, 3.0, splat<V>(2.0))));
    const V xf = xs7 * sigma1_quarters_d;
    // 1/x = 4 T_f (1/dS) / sigma1_quarters, the reciprocal from the same choice (kInvQuarters of lb_step).
    const V inv_sq = sel(separating, sel(away, sel(lesf, 1.0 / 7.0, splat<V>(1.0 / 4.0)), 1.0 / 8.0),
                         sel(vortex_on_chord, 1.0, sel(away, 1.0 / 3.0, splat<V>(1.0 / 2.0))));
    const V lf_w = lag_w_inv(xf, 4.0 * p.Tf() * inv_ds * inv_sq, E_f);
    const V d_f = get_row<V>(s, n_pad, kDF) * E_f + (f_prime - s_f_prime) * lf_w;
    put_row(s, n_pad, kDF, d_f);
    put_row(s, n_pad, kFPrime, f_prime);
    const V fpp = vclamp(f_prime - d_f, 0.0, 1.0);
    const V sqrt_fpp = vsqrt(fpp);
    const I tesf = fpp < get_row<V>(s, n_pad, kFpp);

    // Kirchhoff's law in the lagged separation point about the static point at alpha_E (see lb_step).
    const V cn_f = st_cn + cn_c * (kirchhoff_v(sqrt_fpp) - kirchhoff_v(sqrt_fst));
    // Chord force: the L-B 1989 suction eta C_N^C alpha_E sqrt(f), as the change from the static point.
    const V cc_f = st_cc + p.eta() * cn_c * a_e * (sqrt_fpp - sqrt_fst);
    const V cm_f = st_cm + moment_arm_v(p, fpp) * cn_f - arm_st * st_cn;

    // LB-2e: vortex feed C_V = C_N^C - C_N^f.
    const V c_v = cn_c - cn_f;
    // T_V halved once the vortex has passed the trailing edge ([not confirmed], section 2e sigma3).
    // Three cases of lb_step: whole step on the chord (lag es8, ws4), whole step after the passage
    // (decay only, e^{-2x} = (e^{-x})^2), and the step of the passage (two exponentials, rare).
    // es8, ws4 computed here, where first used, not with es6, es7: a shorter live range (measured ~1 ns).
    const V es8 = exp_neg_v(xs8);
    const V ws4 = lag_w_inv(xs8, p.Tv() * inv_ds, es8);
    const I off = on_chord == 0.0;
    V lv_E = sel(off, 1.0, es8), lv_w = sel(off, 1.0, ws4), E_off = sel(off, es8 * es8, 1.0);
    const I passing = ~off & (on_chord < 1.0);
    if (any(passing)) {
      const V xv0 = xs8 * on_chord, xv1 = xs8 * (1.0 - on_chord) * 2.0;
      const V ev0 = exp_neg_v(xv0), ev1 = exp_neg_v(xv1);
      lv_E = sel(passing, ev0, lv_E);
      lv_w = sel(passing, lag_w(xv0, ev0), lv_w);
      E_off = sel(passing, ev1, E_off);
    }
    const V dcv = (c_v - get_row<V>(s, n_pad, kCV)) * on_chord;  // C_V linear within the step
    V cn_v = get_row<V>(s, n_pad, kCnV) * lv_E + dcv * lv_w;
    // Once the vortex has left the chord it is no longer fed until the clock resets (see lb_step).
    cn_v = cn_v * E_off;
    const V T_sh = 2.0 * (1.0 - fpp) * c.inv_strouhal;
    tau = sel((tau >= p.Tvl() + T_sh) & tesf, 0.0, tau);               // a new vortex may start
    tau = vmin(tau, p.Tvl() + 2.0 * c.inv_strouhal + 1.0);           // bounded, above every reset threshold
    cn_v = sel(cn_v * cn_c < 0.0, 0.0, cn_v);  // vortex lift has the sign of the attached lift
    put_row(s, n_pad, kTauV, tau);
    put_row(s, n_pad, kCnV, cn_v);
    put_row(s, n_pad, kCV, c_v);
    put_row(s, n_pad, kFpp, fpp);
    const V travel = vmin(tau * inv_Tvl, 1.0);
    const V half = sin_pi_unit_v(0.5 * travel);  // 1 - cos(pi t) = 2 sin^2(pi t / 2)
    const V cm_v = sel((tau > 0.0) & (cn_v != 0.0), c.neg2_cp_travel * half * half * cn_v, 0.0);
    cn = cn_f + cn_i + cn_v;
    cc = cc_f;
    cm = cm_f + cm_cq + cm_ia + cm_iq + cm_v;
  }

  V cl = cn * ca + cc * sa;
  V cd = cn * sa - cc * ca;
  // Beyond the cut-out (rare lanes): the blend with the static table, scalar as in lb_step.
  if (any(w_unsteady < 1.0)) {
    for (int l = 0; l < W; ++l) {
      const double w = lane(w_unsteady, l), v = 1.0 - w;
      if (!(w < 1.0)) continue;
      const LbModel::Node st =
          c.model->node_at(lane(alpha, l), Bracket{static_cast<std::size_t>(lane(mb.i, l)), lane(mb.t, l)});
      set_lane(cn, l, w * lane(cn, l) + v * st.cn);
      set_lane(cc, l, w * lane(cc, l) + v * st.cc);
      set_lane(cm, l, w * lane(cm, l) + v * st.cm);
      set_lane(cl, l, w * lane(cl, l) + v * st.cl);
      set_lane(cd, l, w * lane(cd, l) + v * st.cd);
    }
  }
  store(out.cn, cn);
  store(out.cc, cc);
  store(out.cm, cm);
  store(out.cl, cl);
  store(out.cd, cd);
  store(out.cn_circulatory, cn_c);
  store(out.cn_impulsive, cn_i);
}

// The input a padding lane reads in the last block (its state row is padding too): any steady flow.
constexpr LbInput kPadInput{0.0, 0.0, 0.3, 100.0, 1.0, 0.002};

template <class V, bool kFull>
LB_INLINE void run(const LbBatch::Context& c, double* state, std::size_t n, std::size_t n_pad,
                   const LbBatchInput& in, double dt, const LbBatchOutput& out) {
  constexpr std::size_t W = Lanes<V>::W;
  // One call site of step_block per mode: the partial last block goes through the same call with its
  // inputs copied into a padded scratch (one inlined copy of the kernel, not two).
  double bi[5][W], bo[7][W];
  for (std::size_t i = 0; i < n; i += W) {
    const bool whole = i + W <= n;
    if (!whole) {
      const std::size_t m = n - i;
      for (std::size_t l = 0; l < W; ++l) {
        const bool real = l < m;
        bi[0][l] = real ? in.alpha_rad[i + l] : kPadInput.alpha_rad;
        bi[1][l] = real ? in.pitch_rate_rad_s[i + l] : kPadInput.pitch_rate_rad_s;
        bi[2][l] = real ? in.mach[i + l] : kPadInput.mach;
        bi[3][l] = real ? in.speed_m_s[i + l] : kPadInput.speed_m_s;
        bi[4][l] = real ? in.chord_m[i + l] : kPadInput.chord_m;
      }
    }
    const BlockIn bin = whole ? BlockIn{in.alpha_rad + i, in.pitch_rate_rad_s + i, in.mach + i, in.speed_m_s + i,
                                        in.chord_m + i}
                              : BlockIn{bi[0], bi[1], bi[2], bi[3], bi[4]};
    const BlockOut bout = whole ? BlockOut{out.cn + i, out.cc + i, out.cm + i, out.cl + i, out.cd + i,
                                           out.cn_circulatory + i, out.cn_impulsive + i}
                                : BlockOut{bo[0], bo[1], bo[2], bo[3], bo[4], bo[5], bo[6]};
    step_block<V, kFull>(c, state + i, n_pad, bin, dt, bout);
    if (!whole) {
      double* const dst[7] = {out.cn, out.cc, out.cm, out.cl, out.cd, out.cn_circulatory, out.cn_impulsive};
      for (std::size_t j = 0; j < 7; ++j)
        for (std::size_t l = 0; l < n - i; ++l) dst[j][i + l] = bo[j][l];
    }
  }
}

__attribute__((target("avx2"))) void run_avx2(const LbBatch::Context& c, double* state, std::size_t n,
                                              std::size_t n_pad, const LbBatchInput& in, double dt,
                                              const LbBatchOutput& out) {
  if (c.full) run<v4d, true>(c, state, n, n_pad, in, dt, out);
  else run<v4d, false>(c, state, n, n_pad, in, dt, out);
}

void run_portable(const LbBatch::Context& c, double* state, std::size_t n, std::size_t n_pad,
                  const LbBatchInput& in, double dt, const LbBatchOutput& out) {
  if (c.full) run<v2d, true>(c, state, n, n_pad, in, dt, out);
  else run<v2d, false>(c, state, n, n_pad, in, dt, out);
}

// A grid's O(1) bracket index copied flat for the kernel's gathers (AlphaGrid or ClampedGrid: the
// same index lb_step brackets with), plus x with its last node at +inf for the forward-step test.
template <class Grid>
detail::FlatGrid flat_grid(const Grid& grid) {
  detail::FlatGrid g;
  g.x = grid.nodes();
  g.inv_dx = grid.inv_dx();
  g.cell = grid.cells();
  g.inv_h = grid.inv_cell_width();
  g.x_step = g.x;
  g.x_step.back() = std::numeric_limits<double>::infinity();
  const std::size_t n = g.x.size();
  const double inf = std::numeric_limits<double>::infinity();
  for (const std::uint32_t i : g.cell) {
    const double r[detail::FlatGrid::kRecord] = {
        g.x[i], g.inv_dx[i], g.x[i + 1], i + 1 < n - 1 ? g.inv_dx[i + 1] : 0.0,
        g.x_step[i + 1], i + 2 < n ? g.x_step[i + 2] : inf, std::bit_cast<double>(static_cast<std::int64_t>(i)), 0.0};
    g.rec.insert(g.rec.end(), r, r + detail::FlatGrid::kRecord);
  }
  return g;
}

}  // namespace

static_assert(sizeof(LbState) == LbBatch::kStateFields * sizeof(double), "LbState is 17 doubles, no padding");

bool LbBatch::avx2_available() noexcept {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}

LbBatch::LbBatch(const LbModel& model, std::size_t n_elements)
    : model_(&model), n_(n_elements), n_pad_((n_elements + 3) / 4 * 4) {
  const LbModel& m = model;
  static_assert(sizeof(LbModel::Hot) == 4 * sizeof(double) && sizeof(LbModel::Derived) == 2 * sizeof(double));
  state_.assign(kStateFields * n_pad_, 0.0);
  const LbState pad = lb_steady_state(m, kPadInput);
  for (std::size_t i = n_; i < n_pad_; ++i) set_state(i, pad);

  alpha_ = flat_grid(m.table_.alpha_grid());
  mach_ = flat_grid(m.mach_);
  for (const LbModel::ParamSegment& sg : m.segments_) {
    for (const LbMachPoint* q : {&sg.at, &sg.delta}) {
      const double f[12] = {q->cn_alpha_per_rad, q->alpha0_rad, q->cn1, q->cn2, q->Tp, q->Tf,
                            q->Tv,               q->Tvl,        q->eta, q->K0,  q->K1, q->K2};
      segments_.insert(segments_.end(), f, f + 12);
    }
  }

  const LbParameters& P = m.params_;
  ctx_.model = &m;
  ctx_.full = m.options_.mode == LbMode::Full;
  ctx_.shed_wake_lag = m.options_.shed_wake_lag;
  ctx_.min_speed_m_s = P.min_speed_m_s;
  ctx_.cutout_rad = P.cutout_rad;
  ctx_.A1 = P.A1;
  ctx_.A2 = P.A2;
  ctx_.b1 = P.b1;
  ctx_.b2 = P.b2;
  ctx_.A5 = P.A5;
  ctx_.b5 = P.b5;
  ctx_.AB = P.A1 * P.b1 + P.A2 * P.b2;
  ctx_.inv_b1 = m.inv_b1_;
  ctx_.inv_b2 = m.inv_b2_;
  ctx_.inv_b5 = m.inv_b5_;
  ctx_.inv_strouhal = m.inv_strouhal_;
  ctx_.neg2_cp_travel = -P.cp_travel_chord * 2.0;
  ctx_.n_alpha = m.table_.alpha_rad().size();
  ctx_.hot = &m.hot_.front().cn;
  ctx_.f = m.f_.data();
  ctx_.rows = &m.rows_.front().cd0;
  for (const double x : segments_) segments_wide_.insert(segments_wide_.end(), 4, x);
  path_ = avx2_available() ? LbBatchPath::Avx2 : LbBatchPath::Portable;
}

void LbBatch::set_path(LbBatchPath path) {
  if (path == LbBatchPath::Avx2 && !avx2_available())
    throw std::invalid_argument("LbBatch: the AVX2 path was requested on a CPU without AVX2");
  path_ = path;
}

void LbBatch::set_state(std::size_t i, const LbState& s) noexcept {
  const auto v = std::bit_cast<std::array<double, kStateFields>>(s);
  for (std::size_t r = 0; r < kStateFields; ++r) state_[r * n_pad_ + i] = v[r];
}

void LbBatch::set_steady(std::size_t i, const LbInput& in) noexcept { set_state(i, lb_steady_state(*model_, in)); }

LbState LbBatch::state(std::size_t i) const noexcept {
  std::array<double, kStateFields> v;
  for (std::size_t r = 0; r < kStateFields; ++r) v[r] = state_[r * n_pad_ + i];
  return std::bit_cast<LbState>(v);
}

void LbBatch::shift_alpha_history(const double* delta_rad) noexcept {
  double* row = state_.data() + static_cast<std::size_t>(kAlpha) * n_pad_;
  for (std::size_t i = 0; i < n_; ++i) row[i] += delta_rad[i];
}

void LbBatch::step(const LbBatchInput& in, double dt_s, const LbBatchOutput& out) noexcept {
  if (model_->options_.mode == LbMode::QuasiSteady) {  // the static table: the scalar step is already short
    for (std::size_t i = 0; i < n_; ++i) {
      LbState s = state(i);
      const LbOutput o =
          lb_step(*model_, s, {in.alpha_rad[i], in.pitch_rate_rad_s[i], in.mach[i], in.speed_m_s[i], in.chord_m[i], dt_s});
      set_state(i, s);
      out.cn[i] = o.cn;
      out.cc[i] = o.cc;
      out.cm[i] = o.cm;
      out.cl[i] = o.cl;
      out.cd[i] = o.cd;
      out.cn_circulatory[i] = o.cn_circulatory;
      out.cn_impulsive[i] = o.cn_impulsive;
    }
    return;
  }
  // The pointers into this batch's own tables are bound here, not in the constructor, so the defaulted
  // copy and move are right: a copy steps on its own tables, never on those of an object that may be gone.
  ctx_.segments = segments_.data();
  ctx_.segments_wide = segments_wide_.data();
  ctx_.alpha = &alpha_;
  ctx_.mach = &mach_;
  if (path_ == LbBatchPath::Avx2) run_avx2(ctx_, state_.data(), n_, n_pad_, in, dt_s, out);
  else run_portable(ctx_, state_.data(), n_, n_pad_, in, dt_s, out);
}

}  // namespace rotorsim::aero

#undef LB_INLINE
