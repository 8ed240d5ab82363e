// The copy contract of LbBatch (lb_batch.hpp): a batch is a value. A copy or a moved-to batch steps on
// its own tables; destroying the original first (and reusing its memory) changes none of the copy's
// results. Reference: a twin batch that was never copied, stepped with the same inputs (bitwise).
// Under the asan preset a dangling pointer into the destroyed original is a heap-use-after-free.
#include "aero_test_util.hpp"

#include "rotorsim/aero/lb_batch.hpp"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <vector>

namespace rotorsim::aero {
namespace {

constexpr std::size_t kElements = 20;
constexpr double kDt = 0.002;

// Stall-cycle inputs (every element separates and reattaches within 300 steps).
struct Inputs {
  std::vector<double> alpha, rate, mach, speed, chord;
  explicit Inputs(int k) {
    for (std::size_t e = 0; e < kElements; ++e) {
      const double psi = 0.0889 * k + 0.01 * static_cast<double>(e);
      alpha.push_back(0.17 + 0.17 * std::sin(psi));
      rate.push_back(0.17 * 44.4 * std::cos(psi));
      mach.push_back(0.2 + 0.006 * static_cast<double>(e));
      speed.push_back(60.0 + 2.5 * static_cast<double>(e));
      chord.push_back(0.27);
    }
  }
};

struct Outputs {
  std::vector<double> v = std::vector<double>(7 * kElements);
  LbBatchOutput view() {
    double* p = v.data();
    return {p, p + kElements, p + 2 * kElements, p + 3 * kElements, p + 4 * kElements, p + 5 * kElements,
            p + 6 * kElements};
  }
};

// Steps `b` from step k0 to k1 and returns every output bit of every step.
std::vector<std::uint64_t> run(LbBatch& b, int k0, int k1) {
  std::vector<std::uint64_t> out;
  Outputs o;
  for (int k = k0; k < k1; ++k) {
    const Inputs in(k);
    b.step({in.alpha.data(), in.rate.data(), in.mach.data(), in.speed.data(), in.chord.data()}, kDt, o.view());
    for (double x : o.v) out.push_back(std::bit_cast<std::uint64_t>(x));
  }
  return out;
}

// Frees-and-reuses heap memory the size of the destroyed batch's tables, filled with NaN, so a copy that
// still read them would see garbage even without a sanitizer.
void scribble_heap() {
  std::vector<std::unique_ptr<std::vector<double>>> junk;
  for (std::size_t n : {8u, 24u, 64u, 96u, 192u, 256u, 512u, 1024u, 2048u, 4096u})
    for (int i = 0; i < 8; ++i)
      junk.push_back(std::make_unique<std::vector<double>>(n, std::nan("")));
}

using StateBits = std::array<std::uint64_t, LbBatch::kStateFields>;
StateBits bits_of(const LbState& s) { return std::bit_cast<StateBits>(s); }

std::size_t mismatches(const std::vector<std::uint64_t>& a, const std::vector<std::uint64_t>& b) {
  std::size_t n = a.size() == b.size() ? 0 : 1;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) n += a[i] != b[i];
  return n;
}

TEST(LbBatchCopy, CopiesAndMovesStepOnTheirOwnTablesAfterTheOriginalIsGone) {
  const LbModel model = test::load_model("naca23012_lb.yaml");
  LbBatch twin(model, kElements);
  run(twin, 0, 150);
  const std::vector<std::uint64_t> expected = run(twin, 150, 300);

  auto started = [&] {
    auto b = std::make_unique<LbBatch>(model, kElements);
    run(*b, 0, 150);
    return b;
  };
  struct Case { const char* name; std::vector<std::uint64_t> got; };
  std::vector<Case> cases;
  {
    auto original = started();
    LbBatch copy(*original);
    original.reset();
    scribble_heap();
    cases.push_back({"copy-constructed", run(copy, 150, 300)});
  }
  {
    auto original = started();
    LbBatch moved(std::move(*original));
    original.reset();
    scribble_heap();
    cases.push_back({"move-constructed", run(moved, 150, 300)});
  }
  {
    auto original = started();
    LbBatch assigned(model, 3);  // a different size: assignment replaces everything
    assigned = *original;
    original.reset();
    scribble_heap();
    cases.push_back({"copy-assigned", run(assigned, 150, 300)});
  }
  {
    auto original = started();
    LbBatch assigned(model, 3);
    assigned = std::move(*original);
    original.reset();
    scribble_heap();
    cases.push_back({"move-assigned", run(assigned, 150, 300)});
  }
  for (const Case& c : cases) {
    const std::size_t bad = mismatches(c.got, expected);
    std::printf("%s batch after the original was destroyed: %zu of %zu output values differ from the twin "
                "(tolerance: none, bitwise)\n", c.name, bad, expected.size());
    EXPECT_EQ(bad, 0u) << c.name;
  }
}

TEST(LbBatchCopy, ACopyIsIndependentOfItsOriginal) {
  const LbModel model = test::load_model("naca23012_lb.yaml");
  LbBatch a(model, kElements);
  run(a, 0, 100);
  LbBatch b(a);
  const LbState a_before = a.state(7);
  run(b, 100, 160);  // stepping the copy leaves the original where it was
  const LbState a_after = a.state(7);
  EXPECT_EQ(bits_of(a_before), bits_of(a_after));
  // and the original, stepped the same way, lands on the copy's state bit for bit
  run(a, 100, 160);
  EXPECT_EQ(bits_of(a.state(7)), bits_of(b.state(7)));
  EXPECT_NE(bits_of(a.state(7)), bits_of(a_before));
}

}  // namespace
}  // namespace rotorsim::aero
