#include "planner/maps/map_passes.h"

#include <algorithm>

#include "planner/maps/bit_rows.h"
#include "planner/maps/combinatorics.h"
#include "planner/maps/map_rules.h"

namespace microdex::internal {
namespace {

constexpr std::uint64_t kAllBits = ~std::uint64_t{0};

std::uint64_t WordsFor(std::uint64_t bits) { return (bits + 63) / 64; }

void SetLocal(std::vector<std::uint64_t>& words, std::uint64_t i) {
  words[i >> 6] |= std::uint64_t{1} << (i & 63);
}

bool Test(const std::vector<std::uint64_t>& words, int i) {
  return (words[i >> 6] >> (i & 63)) & 1;
}

void Extract(const BitVector& bits, std::uint64_t offset, int count,
             std::vector<std::uint64_t>& out) {
  out.resize(WordsFor(count));
  ExtractBits(bits.words(), offset, count, out);
}

}  // namespace

MapPassInput::MapPassInput(const GraspModel& model_in, FullMaps& out_in)
    : model(model_in),
      out(out_in),
      samples(model_in.samples()),
      sticky(model_in.sticky()),
      nominal(model_in.params().adhesion == AdhesionMode::kNominal) {
  const ModelLoads loads = LoadsOf(model);
  confirm_m = model.params().min_margin > 0 || loads.w_ext != Vec3{};
  minus_w_ext = -loads.w_ext;
  minus_w_ext_sub = -loads.w_ext - loads.w_sub;
  admissible.resize(samples);
  for (int j = 0; j < samples; ++j) admissible[j] = model.sampled().sample(j).admissible;
  admissible_pairs = BitVector(out.max_k >= 2 ? Binomial(samples, 2) : 0);
}

void PairPass::operator()(int b) {
  const GraspModel& model = in_.model;
  FullMaps& out = in_.out;
  if (!in_.admissible[b]) return;
  const int single[] = {b};
  if (model.InM(single)) {
    SetBitAtomic(out.M[1].words(), b);
    if (!out.i_equals_m && model.InI(single)) SetBitAtomic(out.I[1].words(), b);
  }
  if (out.max_k < 2 || b == 0) return;
  const std::uint64_t words = WordsFor(b);
  ok_.assign(words, 0);
  m_.assign(words, 0);
  i_.assign(words, 0);
  for (int a = 0; a < b; ++a) {
    if (!in_.admissible[a] || !model.DiscsClear(a, b)) continue;
    SetLocal(ok_, a);
    const int pair[] = {a, b};
    if (!model.InM(pair)) continue;
    SetLocal(m_, a);
    if (!out.i_equals_m && model.InI(pair)) SetLocal(i_, a);
  }
  const std::uint64_t base = Binomial(b, 2);
  OrBitsAtomic(in_.admissible_pairs.words(), base, ok_, b);
  OrBitsAtomic(out.M[2].words(), base, m_, b);
  if (!out.i_equals_m) OrBitsAtomic(out.I[2].words(), base, i_, b);
}

// docs/model.md section 5, exploited: monotonicity (an admissible triple with a pair in M_2
// is in M_3; with a pair in I_2 and in M_3, it is in I_3), so only triples without
// such a pair need the strict test; D_3 (eq. 9) needs the remaining pair in M_2 and
// q in W(pair), with q formed exactly as GraspModel::InD forms it. Without adhesion,
// q = -w_ext, which M_2 already holds. The strict test cuts the pair's PolarCone
// exactly as GraspModel cuts it; for W(pair), the pair's PolarPolygon filter decides
// clear cases and the rest go to PolarCone.
TriplePass::TriplePass(MapPassInput& input)
    : in_(input), strict_(input.samples), edges_(input.samples), pull_off_sum_(input.samples) {}

void TriplePass::operator()(int x) {
  if (x == 0 || !in_.admissible[x]) return;
  const std::uint64_t pairs_x = Binomial(x, 2);
  Extract(in_.admissible_pairs, pairs_x, x, ok_x_);
  if (std::none_of(ok_x_.begin(), ok_x_.end(), [](std::uint64_t w) { return w != 0; })) return;
  Extract(in_.out.M[2], pairs_x, x, m_x_);
  if (!in_.out.i_equals_m) Extract(in_.out.I[2], pairs_x, x, i_x_);
  PreparePairs(x);
  for (int c = x + 1; c < in_.samples; ++c) TriplesWithLargest(x, c);
  if (in_.sticky) {
    for (int b = 1; b < x; ++b) RemoveMiddle(b, x);
  }
}

void TriplePass::PreparePairs(int x) {
  ForEachSetBit(ok_x_.data(), ok_x_.size(), [&](int a) {
    if (!Test(m_x_, a)) {
      strict_[a].Reset(in_.model, a, x);
    } else if (in_.sticky) {
      edges_[a].Reset(in_.model, a, x);
      pull_off_sum_[a] = (Vec3{} + in_.model.wrenches(a).pull_off) + in_.model.wrenches(x).pull_off;
    }
  });
}

void TriplePass::TriplesWithLargest(int x, int c) {
  FullMaps& out = in_.out;
  if (!in_.admissible[c]) return;
  const std::uint64_t pairs_c = Binomial(c, 2);
  const std::uint64_t xc = pairs_c + x;
  if (!in_.admissible_pairs.Get(xc)) return;
  const std::uint64_t words = WordsFor(x);
  Extract(in_.admissible_pairs, pairs_c, x, ok_c_);
  Extract(out.M[2], pairs_c, x, m_c_);
  const bool m_xc = out.M[2].Get(xc);
  valid_.resize(words);
  m3_.resize(words);
  bool any = false;
  for (std::uint64_t w = 0; w < words; ++w) {
    valid_[w] = ok_x_[w] & ok_c_[w];
    m3_[w] = valid_[w] & (m_xc ? kAllBits : (m_x_[w] | m_c_[w]));
    any = any || valid_[w] != 0;
  }
  if (!any) return;
  for (std::uint64_t w = 0; w < words; ++w) {
    const std::uint64_t candidates = valid_[w] & ~m3_[w];
    ForEachSetBit(&candidates, 1, [&](int bit) {
      const int a = static_cast<int>(w * 64) + bit;
      const int triple[] = {a, x, c};
      if (strict_[a].SpansWith(c) && (!in_.confirm_m || in_.model.InM(triple))) {
        m3_[w] |= std::uint64_t{1} << bit;
      }
    });
  }
  const std::uint64_t rank_base = Binomial(c, 3) + Binomial(x, 2);
  OrBitsAtomic(out.M[3].words(), rank_base, m3_, x);
  if (!out.i_equals_m) FillI(x, c, xc, rank_base);
  FillD(x, c, m_xc, rank_base);
}

// docs/model.md section 5, I_k (eq. 10).
void TriplePass::FillI(int x, int c, std::uint64_t xc, std::uint64_t rank_base) {
  FullMaps& out = in_.out;
  const std::uint64_t words = WordsFor(x);
  Extract(out.I[2], Binomial(c, 2), x, i_c_);
  const bool i_xc = out.I[2].Get(xc);
  i3_.resize(words);
  for (std::uint64_t w = 0; w < words; ++w) {
    i3_[w] = m3_[w] & (i_xc ? kAllBits : (i_x_[w] | i_c_[w]));
    const std::uint64_t candidates = m3_[w] & ~i3_[w];
    ForEachSetBit(&candidates, 1, [&](int bit) {
      const int triple[] = {static_cast<int>(w * 64) + bit, x, c};
      if (in_.model.InW(triple, in_.minus_w_ext_sub)) i3_[w] |= std::uint64_t{1} << bit;
    });
  }
  OrBitsAtomic(out.I[3].words(), rank_base, i3_, x);
}

// D_3 bits of {a, x, c}: removing a (position 0), x (1; with adhesion see
// RemoveMiddle) and c (2).
void TriplePass::FillD(int x, int c, bool m_xc, std::uint64_t rank_base) {
  const GraspModel& model = in_.model;
  const std::uint64_t words = WordsFor(x);
  d_row_.assign(WordsFor(3 * static_cast<std::uint64_t>(x)), 0);
  if (m_xc) {
    if (in_.sticky) edges_xc_.Reset(model, x, c);
    const Vec3 sum_xc = (Vec3{} + model.wrenches(x).pull_off) + model.wrenches(c).pull_off;
    ForEachSetBit(valid_.data(), words, [&](int a) {
      if (in_.sticky) {
        const Vec3 q = in_.minus_w_ext - model.wrenches(a).pull_off;
        if (!edges_xc_.Contains(in_.nominal ? q - sum_xc : q)) return;
      }
      SetLocal(d_row_, 3 * static_cast<std::uint64_t>(a));
    });
  }
  const Vec3 q_c = in_.minus_w_ext - model.wrenches(c).pull_off;
  for (std::uint64_t w = 0; w < words; ++w) {
    const std::uint64_t remove_c = valid_[w] & m_x_[w];
    ForEachSetBit(&remove_c, 1, [&](int bit) {
      const int a = static_cast<int>(w * 64) + bit;
      if (in_.sticky && !edges_[a].Contains(in_.nominal ? q_c - pull_off_sum_[a] : q_c)) return;
      SetLocal(d_row_, 3 * static_cast<std::uint64_t>(a) + 2);
    });
    if (!in_.sticky) {
      const std::uint64_t remove_x = valid_[w] & m_c_[w];
      ForEachSetBit(&remove_x, 1, [&](int bit) { SetLocal(d_row_, 3 * (w * 64 + bit) + 1); });
    }
  }
  OrBitsAtomic(in_.out.D[3].words(), 3 * rank_base, d_row_, 3 * static_cast<std::uint64_t>(x));
}

// With adhesion: the D_3 bits of {a, b, x}, a < b < x, for removing b, which leaves
// the pair {a, x} whose edge polygon this task holds.
void TriplePass::RemoveMiddle(int b, int x) {
  if (!Test(ok_x_, b)) return;
  Extract(in_.admissible_pairs, Binomial(b, 2), b, ok_b_);
  const std::uint64_t words = WordsFor(b);
  d_row_.assign(WordsFor(3 * static_cast<std::uint64_t>(b)), 0);
  const Vec3 q = in_.minus_w_ext - in_.model.wrenches(b).pull_off;
  bool any = false;
  for (std::uint64_t w = 0; w < words; ++w) {
    const std::uint64_t candidates = ok_b_[w] & ok_x_[w] & m_x_[w];
    ForEachSetBit(&candidates, 1, [&](int bit) {
      const int a = static_cast<int>(w * 64) + bit;
      if (!edges_[a].Contains(in_.nominal ? q - pull_off_sum_[a] : q)) return;
      SetLocal(d_row_, 3 * static_cast<std::uint64_t>(a) + 1);
      any = true;
    });
  }
  if (!any) return;
  const std::uint64_t rank_base = Binomial(x, 3) + Binomial(b, 2);
  OrBitsAtomic(in_.out.D[3].words(), 3 * rank_base, d_row_, 3 * static_cast<std::uint64_t>(b));
}

}  // namespace microdex::internal
