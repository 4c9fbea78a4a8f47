// The byte format of the MPI messages (core/distributed/wire.h): values, strings and arrays
// come back as written, in order, and a short or inconsistent buffer throws instead of reading
// past its end.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/distributed/wire.h"
#include "core/store/workspace.h"
#include "core/util/error.h"

namespace aerotri::distributed {
namespace {

TEST(Wire, ValuesStringsAndArraysComeBackInOrder) {
  ByteWriter w;
  w.Put<uint64_t>(0x0123456789abcdefull);
  w.Put(-2.5e-300);
  w.PutString("IMG_0001.tif");
  w.PutString("");
  const std::vector<Keypoint> keypoints = {{1.5f, 2.25f, 3.0f, 359.9f}, {-0.5f, 0.f, 1.f, 0.f}};
  w.PutVector(keypoints);
  w.PutVector(std::vector<uint8_t>{0, 255, 7});
  w.Put(std::array<double, 9>{1, 2, 3, 4, 5, 6, 7, 8, 9});
  const std::vector<uint8_t> bytes = w.bytes();
  // 8 + 8 + (8 + 12) + 8 + (8 + 2 * 16) + (8 + 3) + 72
  EXPECT_EQ(bytes.size(), 8u + 8 + 20 + 8 + 40 + 11 + 72);

  ByteReader r(bytes);
  EXPECT_EQ(r.Get<uint64_t>(), 0x0123456789abcdefull);
  EXPECT_EQ(r.Get<double>(), -2.5e-300);
  EXPECT_EQ(r.GetString(), "IMG_0001.tif");
  EXPECT_EQ(r.GetString(), "");
  const auto k = r.GetVector<Keypoint>();
  ASSERT_EQ(k.size(), 2u);
  EXPECT_EQ(k[0].x, 1.5f);
  EXPECT_EQ(k[0].orientation, 359.9f);
  EXPECT_EQ(k[1].x, -0.5f);
  EXPECT_EQ(r.GetVector<uint8_t>(), (std::vector<uint8_t>{0, 255, 7}));
  const auto tail = r.Get<std::array<double, 9>>();
  EXPECT_EQ(tail[8], 9.0);
  EXPECT_TRUE(r.AtEnd());
  EXPECT_THROW(r.Get<uint8_t>(), InternalError);
}

TEST(Wire, ShortOrInconsistentBuffersThrow) {
  ByteWriter w;
  w.PutString("abcdef");
  std::vector<uint8_t> bytes = w.bytes();
  bytes.resize(bytes.size() - 1);  // one byte of the string missing
  ByteReader r1(bytes);
  EXPECT_THROW(r1.GetString(), InternalError);
  // An array length far beyond the buffer: no allocation of it, an error.
  ByteWriter big;
  big.Put<uint64_t>(uint64_t{1} << 60);
  ByteReader r2(big.bytes());
  EXPECT_THROW(r2.GetVector<Keypoint>(), InternalError);
  const std::vector<uint8_t> three = {1, 2, 3};
  ByteReader r3(three);
  EXPECT_THROW(r3.Get<uint64_t>(), InternalError);
}

}  // namespace
}  // namespace aerotri::distributed
