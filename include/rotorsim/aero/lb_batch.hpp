// Leishman-Beddoes step of many sections at once: the state of n elements held as structure of
// arrays and stepped in one call, 4 elements per AVX2 instruction (2 per SSE2 instruction on a CPU
// without AVX2, chosen at run time). Same physics as lb_step, operation for operation, so the result
// of each element is bit-identical to lb_step's (no FMA: the default SSE2 build of lb_step has none).
// All allocation is in the constructor; step() allocates nothing, locks nothing, does no I/O.
#pragma once

#include "rotorsim/aero/leishman_beddoes.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rotorsim::aero {

// Instruction set of the batch kernel. Portable is SSE2 (every x86-64 CPU); Avx2 needs the CPU to
// support it (LbBatch::avx2_available()). Both give the same bits.
enum class LbBatchPath { Portable, Avx2 };

// Inputs of one step, n values each (structure of arrays, caller-owned, no alignment required).
// Units and meaning as in LbInput; dt_s is one for the whole batch.
struct LbBatchInput {
  const double* alpha_rad;
  const double* pitch_rate_rad_s;
  const double* mach;
  const double* speed_m_s;
  const double* chord_m;
};

// Outputs of one step, n values each (caller-owned), as in LbOutput.
struct LbBatchOutput {
  double* cn;
  double* cc;
  double* cm;
  double* cl;
  double* cd;
  double* cn_circulatory;
  double* cn_impulsive;
};

namespace detail {
// The O(1) bracket index of an AlphaGrid / ClampedGrid (copied from the model's own grids), flat for
// the gathers of the kernel; the kernel's bracket mirrors their bracket() (the batch tests compare
// every output bit with lb_step, so a divergence shows there).
struct FlatGrid {
  std::vector<double> x, inv_dx;
  std::vector<double> x_step;  // x with its last node replaced by +inf: the forward-step test in one compare
  std::vector<std::uint32_t> cell;
  double inv_h = 0.0;
  // Per cell k, i = cell[k]: the bracket before and after one forward step in one 64-byte record,
  // {x[i], inv_dx[i], x[i+1], inv_dx[i+1], x_step[i+1], x_step[i+2], bits of i, 0}, so a lane's
  // bracket is two vector loads instead of a chain of dependent gathers (cell, step tests, x, 1/dx).
  static constexpr std::size_t kRecord = 8;
  std::vector<double> rec;
};
}  // namespace detail

// Copy contract: a batch is a value. Copying (or moving) it gives an independent batch with the same
// element states, its own tables and the same model; the original may then be destroyed (the model must
// outlive every copy). Copying allocates: do it at set-up or around a trim, not inside a frame.
class LbBatch {
 public:
  // `model` must outlive the batch (its node tables are read in place). Every element starts at the
  // zero state; set_state / set_steady put each one where it should start. Path: Avx2 if the CPU has it.
  LbBatch(const LbModel& model, std::size_t n_elements);

  std::size_t size() const noexcept { return n_; }
  const LbModel& model() const noexcept { return *model_; }

  void set_state(std::size_t i, const LbState& s) noexcept;
  // lb_steady_state of element i at `in` (in.dt_s is not used).
  void set_steady(std::size_t i, const LbInput& in) noexcept;
  LbState state(std::size_t i) const noexcept;
  // Adds delta_rad[i] to element i's stored angle of the last step (LbState::alpha_rad), n values: the next
  // step's rate of alpha (the impulsive alpha terms and the stall logic's direction) then leaves that part of
  // the change out. For a caller whose inflow model carries a part of the flow's unsteadiness itself (the rotor:
  // the wake's induced-flow change, rotor_model.hpp). The circulatory loads still see the whole angle.
  void shift_alpha_history(const double* delta_rad) noexcept;

  // Advances every element by dt_s (> 0), reading in.*[0..n) and writing out.*[0..n); the same as
  // lb_step(model, state_i, {alpha_i, pitch_rate_i, mach_i, speed_i, chord_i, dt_s}) for each i.
  void step(const LbBatchInput& in, double dt_s, const LbBatchOutput& out) noexcept;

  static bool avx2_available() noexcept;
  LbBatchPath path() const noexcept { return path_; }
  // Forces a path (tests, benchmarks); Avx2 on a CPU without it throws std::invalid_argument.
  void set_path(LbBatchPath path);

  // The constant part of a step the kernel reads: model constants and pointers into the model's
  // tables (public so the kernel, a free function of the implementation, can take it). The four
  // pointers into the batch's own tables (segments, segments_wide, alpha, mach) are set by step().
  struct Context {
    const LbModel* model;
    bool full;           // LbMode::Full, else AttachedOnly
    bool shed_wake_lag;
    double min_speed_m_s, cutout_rad;
    double A1, A2, b1, b2, A5, b5, AB;  // AB = A1 b1 + A2 b2
    double inv_b1, inv_b2, inv_b5;      // 1 / b_i (the same quotients as lb_step's)
    double inv_strouhal;                // 1 / St_sh
    double neg2_cp_travel;              // -x_cp bar * 2
    std::size_t n_alpha;                // nodes per Mach row
    const double* hot;                  // model's cn, cc, cm, f records (stride 4)
    const double* f;                    // model's f array
    const double* rows;                 // model's per-row cd0, cm0 (stride 2)
    const double* segments;             // lb parameter segments, kSegmentStride doubles each
    const double* segments_wide;        // the same, each double repeated 4 times (vector loads, no broadcast)
    const detail::FlatGrid* alpha;
    const detail::FlatGrid* mach;       // the model's one Mach grid (table rows and parameter points)
  };
  // Per segment: 12 fields at the lower point, then their 12 differences to the upper one, in the
  // order cn_alpha, alpha0, cn1, cn2, Tp, Tf, Tv, Tvl, eta, K0, K1, K2.
  static constexpr std::size_t kSegmentStride = 24;

  // Number of LbState fields, the rows of the state array.
  static constexpr std::size_t kStateFields = 17;

 private:
  const LbModel* model_;
  std::size_t n_ = 0, n_pad_ = 0;  // n_pad_: n rounded up to the widest vector (4)
  LbBatchPath path_ = LbBatchPath::Portable;
  std::vector<double> state_;      // kStateFields rows of n_pad_ (LbState field order)
  std::vector<double> segments_, segments_wide_;
  detail::FlatGrid alpha_, mach_;
  Context ctx_{};
};

}  // namespace rotorsim::aero
