#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "cloudlayer/ContactSheet.h"
#include "cloudlayer/Errors.h"

using namespace cloudlayer;

TEST(ContactSheet, ChoosesEvenlyWithFirstAndLast)
{
  const auto chosen = chooseContactSheetFrames(31, 4);
  ASSERT_EQ(chosen.size(), 4u);
  EXPECT_EQ(chosen.front(), 0u);
  EXPECT_EQ(chosen.back(), 30u);
  EXPECT_EQ(chosen[1], 10u);
  EXPECT_EQ(chosen[2], 20u);
  for (std::size_t count : { 1u, 2u, 3u, 7u, 12u, 100u })
  {
    for (std::size_t most : { 1u, 2u, 5u, 12u, 40u })
    {
      const auto c = chooseContactSheetFrames(count, most);
      ASSERT_EQ(c.size(), std::min(count, most)) << count << " " << most;
      for (std::size_t k = 1; k < c.size(); ++k)
      {
        EXPECT_LT(c[k - 1], c[k]) << "strictly increasing";
      }
      EXPECT_LT(c.back(), count);
      if (c.size() >= 2)
      {
        EXPECT_EQ(c.front(), 0u);
        EXPECT_EQ(c.back(), count - 1);
      }
    }
  }
  EXPECT_TRUE(chooseContactSheetFrames(0, 3).empty());
  EXPECT_THROW(chooseContactSheetFrames(5, 0), InputError);
}

TEST(ContactSheet, LayoutIsNearlySquareAndHoldsEveryThumbnail)
{
  const ContactSheetLayout l = contactSheetLayout(12, 1280, 720, 240, 6, 4);
  EXPECT_EQ(l.thumbWidth, 240);
  EXPECT_EQ(l.thumbHeight, 135); // 240 * 720 / 1280
  EXPECT_GE(l.columns * l.rows, 12);
  EXPECT_EQ(l.width, l.columns * (240 + 4) + 4);
  EXPECT_EQ(l.height, l.rows * (135 + 4) + 4);
  // 16:9 thumbnails: 3 columns x 4 rows (736 x 560) is closer to square than 4 x 3 (980 x 421).
  EXPECT_EQ(l.columns, 3);
  EXPECT_EQ(l.rows, 4);
  const ContactSheetLayout one = contactSheetLayout(1, 64, 32, 1000);
  EXPECT_EQ(one.columns, 1);
  EXPECT_EQ(one.thumbWidth, 64) << "never larger than the frame";
  EXPECT_THROW(contactSheetLayout(0, 64, 32, 16), InputError);
  EXPECT_THROW(contactSheetLayout(3, 0, 32, 16), InputError);
}

TEST(ContactSheet, BoxReduceAveragesBlocks)
{
  // 4x2 image: left 2x2 block value 10, right 2x2 block value 30 -> 2x1 gives 10 and 30.
  std::vector<std::uint8_t> px;
  for (int y = 0; y < 2; ++y)
  {
    for (int x = 0; x < 4; ++x)
    {
      const std::uint8_t v = x < 2 ? 10 : 30;
      px.insert(px.end(), { v, std::uint8_t(v + 1), std::uint8_t(v + 2) });
    }
  }
  const auto out = boxReduce({ px, 4, 2, 3 }, 2, 1);
  ASSERT_EQ(out.size(), 6u);
  EXPECT_EQ(out[0], 10);
  EXPECT_EQ(out[2], 12);
  EXPECT_EQ(out[3], 30);
  // The mean is kept for a size that does not divide (3 -> 2 columns of a constant image).
  std::vector<std::uint8_t> flat(5 * 3 * 3, 77);
  for (std::uint8_t v : boxReduce({ flat, 5, 3, 3 }, 2, 2))
  {
    EXPECT_EQ(v, 77);
  }
  EXPECT_THROW(boxReduce({ px, 4, 2, 3 }, 5, 1), InputError);
  EXPECT_THROW(boxReduce({ px, 4, 2, 4 }, 2, 1), InputError);
}

TEST(ContactSheet, FirstFrameSitsTopLeftAsSeen)
{
  const std::uint8_t bg[3] = { 0, 0, 0 };
  std::vector<std::uint8_t> a(8 * 4 * 3, 200), b(8 * 4 * 3, 100), c(8 * 4 * 3, 50);
  const ImageView8 frames[] = { { a, 8, 4, 3 }, { b, 8, 4, 3 }, { c, 8, 4, 3 } };
  const ContactSheetLayout l = contactSheetLayout(3, 8, 4, 4, 2, 1);
  ASSERT_EQ(l.columns, 2);
  ASSERT_EQ(l.rows, 2);
  const auto pixel = [&](const std::vector<std::uint8_t>& s, int x, int yFromTop, bool bottomUp)
  {
    const int y = bottomUp ? l.height - 1 - yFromTop : yFromTop;
    return s[(std::size_t(y) * std::size_t(l.width) + std::size_t(x)) * 3];
  };
  for (bool bottomUp : { false, true })
  {
    const auto sheet = composeContactSheet(frames, l, 8, 4, bg, bottomUp);
    ASSERT_EQ(sheet.size(), std::size_t(l.width * l.height * 3));
    EXPECT_EQ(pixel(sheet, 0, 0, bottomUp), 0) << "gap";
    EXPECT_EQ(pixel(sheet, 1, 1, bottomUp), 200) << "frame 0 top left";
    EXPECT_EQ(pixel(sheet, 1 + 4 + 1, 1, bottomUp), 100) << "frame 1 top right";
    EXPECT_EQ(pixel(sheet, 1, 1 + 2 + 1, bottomUp), 50) << "frame 2 second row";
    EXPECT_EQ(pixel(sheet, 1 + 4 + 1, 1 + 2 + 1, bottomUp), 0) << "empty cell";
  }
  std::vector<std::uint8_t> small(4 * 4 * 3, 1);
  const ImageView8 wrong[] = { { small, 4, 4, 3 } };
  EXPECT_THROW(composeContactSheet(wrong, l, 8, 4, bg, false), InputError);
}
