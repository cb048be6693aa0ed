// panel_name_kind: the kind of piece a GarmentCode panel name names (eval stitches --by-names).
#include "seamnet/eval/stitch_eval.h"

#include <gtest/gtest.h>

namespace seamnet {
namespace {

TEST(PanelNameKind, DropsSidesFrontBackMarksAndNumbers) {
  EXPECT_EQ(panel_name_kind("left_sleeve_f"), "sleeve");
  EXPECT_EQ(panel_name_kind("right_sleeve_b"), "sleeve");
  EXPECT_EQ(panel_name_kind("sl_right_cuff_skirt_b"), "sl_cuff_skirt");
  EXPECT_EQ(panel_name_kind("pant_f_l"), "pant");
  EXPECT_EQ(panel_name_kind("pant_l_cuff_f"), "pant_cuff");
  EXPECT_EQ(panel_name_kind("right_ftorso"), "torso");
  EXPECT_EQ(panel_name_kind("left_btorso"), "torso");
  EXPECT_EQ(panel_name_kind("skirt_panel_3"), "skirt_panel");
  EXPECT_EQ(panel_name_kind("right_collar_front"), "collar_front");
  EXPECT_EQ(panel_name_kind("wb_back"), "wb_back");
  // Nothing but marks: the name itself.
  EXPECT_EQ(panel_name_kind("left"), "left");
  EXPECT_EQ(panel_name_kind("b"), "b");
  EXPECT_EQ(panel_name_kind("panel_0"), "panel");
  EXPECT_EQ(panel_name_kind(""), "");
}

}  // namespace
}  // namespace seamnet
