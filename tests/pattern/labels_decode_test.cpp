// decode_labels: interchangeable panels get their labels together, in proportion to the group's
// mean probabilities; everything else is argmax.
#include <gtest/gtest.h>

#include <algorithm>

#include "seamnet/core/error.h"
#include "seamnet/pattern/labels.h"

namespace seamnet {
namespace {

std::vector<float> probs(std::initializer_list<std::pair<int, float>> entries) {
  std::vector<float> p(kNumLabels, 0.0f);
  for (const auto& [c, v] : entries) p[c] = v;
  return p;
}

TEST(DecodeLabels, SingletonsAreArgmax) {
  const auto l = decode_labels({probs({{2, 0.7f}, {3, 0.3f}}), probs({{2, 0.4f}, {3, 0.6f}})}, {0, 1});
  EXPECT_EQ(l, (std::vector<int>{2, 3}));
}

TEST(DecodeLabels, TwoIdenticalCuffsBecomeLeftAndRight) {
  // Both 55 % left: quotas ⌊1.1⌋ = 1 left, ⌊0.9⌋ = 0 right, the last place to the larger
  // remainder (right, 0.9).
  const auto p = probs({{2, 0.55f}, {3, 0.45f}});
  auto l = decode_labels({p, p, probs({{4, 1.0f}})}, {0, 0, 1});
  EXPECT_EQ(l[2], 4);
  std::sort(l.begin(), l.begin() + 2);
  EXPECT_EQ(l[0], 2);
  EXPECT_EQ(l[1], 3);
}

TEST(DecodeLabels, PanelsTakeTheLabelTheyPreferWithinTheirGroup) {
  // Nearly identical panels: the one leaning right gets "right".
  const auto l = decode_labels({probs({{2, 0.52f}, {3, 0.48f}}), probs({{2, 0.48f}, {3, 0.52f}})}, {0, 0});
  EXPECT_EQ(l, (std::vector<int>{2, 3}));
}

TEST(DecodeLabels, FourPantsCuffsGetFourLabels) {
  const auto p = probs({{8, 0.25f}, {9, 0.25f}, {10, 0.25f}, {11, 0.25f}});
  auto l = decode_labels({p, p, p, p}, {0, 0, 0, 0});
  std::sort(l.begin(), l.end());
  EXPECT_EQ(l, (std::vector<int>{8, 9, 10, 11}));
}

TEST(DecodeLabels, ConfidentGroupKeepsOneLabel) {
  // Two identical waistband pieces, both surely waistband: both waistband.
  const auto p = probs({{1, 0.98f}, {4, 0.02f}});
  EXPECT_EQ(decode_labels({p, p}, {0, 0}), (std::vector<int>{1, 1}));
}

TEST(DecodeLabels, BadSizesThrow) {
  EXPECT_THROW(decode_labels({probs({{0, 1.0f}})}, {0, 1}), Error);
  EXPECT_THROW(decode_labels({probs({{0, 1.0f}}), std::vector<float>(3, 0.3f)}, {0, 0}), Error);
}

}  // namespace
}  // namespace seamnet
