#include <gtest/gtest.h>

#include "cloudlayer/Errors.h"
#include "cloudlayer/ImpostorPool.h"

using namespace cloudlayer;

TEST(ImpostorPool, NeverExceedsItsCapAndEvictsTheLeastRecentlyUsed)
{
  const std::uint64_t cap = 3 * impostorTextureBytes(64);
  ImpostorPool pool(cap, 100);
  std::uint64_t frame = 1;
  for (std::size_t cloud = 0; cloud < 3; ++cloud)
  {
    const auto g = pool.acquire(cloud, 64, frame++);
    ASSERT_TRUE(g);
    EXPECT_TRUE(g->created);
    EXPECT_TRUE(g->evicted.empty());
  }
  EXPECT_EQ(pool.bytes(), cap);
  pool.markUsed(0, frame); // cloud 0 recently drawn: cloud 1 is now the least recently used
  ++frame;
  const auto g = pool.acquire(3, 64, frame);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->evicted, (std::vector<std::size_t>{ 1 }));
  EXPECT_EQ(g->destroyed.size(), 1u);
  EXPECT_FALSE(pool.textureOf(1));
  EXPECT_TRUE(pool.textureOf(0));
  EXPECT_LE(pool.bytes(), cap);

  // Many clouds, random sizes: never above the cap.
  for (int i = 0; i < 500; ++i)
  {
    ++frame;
    const int res = 16 << (i * 7 % 3);
    pool.acquire(std::size_t(i % 17), res, frame);
    EXPECT_LE(pool.bytes(), cap);
  }
}

TEST(ImpostorPool, KeepsASameSizeTextureAndReusesFreeOnes)
{
  ImpostorPool pool(impostorTextureBytes(128) * 8, 100);
  const auto a = pool.acquire(7, 128, 1);
  ASSERT_TRUE(a);
  const auto again = pool.acquire(7, 128, 2);
  ASSERT_TRUE(again);
  EXPECT_TRUE(again->reused);
  EXPECT_EQ(again->handle, a->handle);
  pool.release(7);
  EXPECT_EQ(pool.freeCount(), 1u);
  const auto other = pool.acquire(8, 128, 3); // takes the free one, creates nothing
  ASSERT_TRUE(other);
  EXPECT_FALSE(other->created);
  EXPECT_EQ(other->handle, a->handle);
  EXPECT_EQ(pool.textureCount(), 1u);
  // Another size: the old one returns to the free list.
  const auto bigger = pool.acquire(8, 256, 4);
  ASSERT_TRUE(bigger);
  EXPECT_TRUE(bigger->created);
  EXPECT_EQ(pool.freeCount(), 1u);
  EXPECT_EQ(pool.resolutionOf(bigger->handle), 256);
}

TEST(ImpostorPool, CloudsDrawnThisFrameAreNeverEvictedAndFailureChangesNothing)
{
  ImpostorPool pool(2 * impostorTextureBytes(64), 100);
  ASSERT_TRUE(pool.acquire(0, 64, 5));
  ASSERT_TRUE(pool.acquire(1, 64, 5));
  const auto before = pool.bytes();
  EXPECT_FALSE(pool.acquire(2, 64, 5)); // both used in frame 5
  EXPECT_EQ(pool.bytes(), before);
  EXPECT_TRUE(pool.textureOf(0));
  EXPECT_TRUE(pool.textureOf(1));
  EXPECT_FALSE(pool.acquire(2, 128, 6)); // bigger than the cap
  EXPECT_TRUE(pool.textureOf(0));
  EXPECT_TRUE(pool.acquire(2, 64, 6)); // frame 6: one can go
}

TEST(ImpostorPool, OutOfViewCloudsReturnTheirTextures)
{
  ImpostorPool pool(impostorTextureBytes(64) * 8, 100);
  ASSERT_TRUE(pool.acquire(0, 64, 1));
  ASSERT_TRUE(pool.acquire(1, 64, 1));
  for (std::uint64_t f = 2; f <= 101; ++f)
  {
    pool.markUsed(1, f);
    EXPECT_TRUE(pool.releaseOutOfView(f).empty()) << f;
  }
  EXPECT_EQ(pool.releaseOutOfView(102), (std::vector<std::size_t>{ 0 })); // 101 frames unused
  EXPECT_FALSE(pool.textureOf(0));
  EXPECT_TRUE(pool.textureOf(1));
  EXPECT_EQ(pool.freeCount(), 1u);
  EXPECT_EQ(pool.clear().size(), 2u);
  EXPECT_EQ(pool.bytes(), 0u);
  EXPECT_THROW(ImpostorPool(100, 0), InputError);
  EXPECT_THROW(pool.acquire(0, 0, 1), InputError);
}

// removeCloud: the removed cloud's texture goes to the free list, the clouds after it keep
// their textures under an index one lower, those before it are untouched.
TEST(ImpostorPool, RemoveCloudFreesItsTextureAndRenumbersTheRest)
{
  ImpostorPool pool(impostorTextureBytes(64) * 8);
  std::uint64_t frame = 1;
  std::vector<ImpostorPool::Handle> handles;
  for (std::size_t c = 0; c < 4; ++c)
  {
    const auto g = pool.acquire(c, 64, frame);
    ASSERT_TRUE(g.has_value());
    handles.push_back(g->handle);
  }
  pool.removeCloud(1);
  EXPECT_EQ(pool.textureCount(), 4u);
  EXPECT_EQ(pool.freeCount(), 1u);
  EXPECT_EQ(pool.textureOf(0), handles[0]);
  EXPECT_EQ(pool.textureOf(1), handles[2]);
  EXPECT_EQ(pool.textureOf(2), handles[3]);
  EXPECT_FALSE(pool.textureOf(3).has_value());
  // The freed texture serves the next request of its size.
  const auto g = pool.acquire(7, 64, ++frame);
  ASSERT_TRUE(g.has_value());
  EXPECT_EQ(g->handle, handles[1]);
  EXPECT_FALSE(g->created);
  pool.removeCloud(42); // a cloud holding nothing: no change
  EXPECT_EQ(pool.freeCount(), 0u);
}

TEST(ImpostorPool, ADetachedTextureIsKeptApartUntilReleasedAndNeverEvicted)
{
  // Room for exactly two 64^2 textures.
  ImpostorPool pool(2 * impostorTextureBytes(64), 100);
  ASSERT_TRUE(pool.acquire(0, 64, 1));
  EXPECT_TRUE(pool.fitsWithoutEviction(64)); // 1 held + 1 new fit
  const auto old = pool.detach(0);
  ASSERT_TRUE(old);
  EXPECT_FALSE(pool.textureOf(0));
  EXPECT_EQ(pool.detachedCount(), 1u);
  EXPECT_EQ(pool.freeCount(), 0u); // detached is not free: acquire must not hand it out
  const auto fresh = pool.acquire(0, 64, 2);
  ASSERT_TRUE(fresh);
  EXPECT_TRUE(fresh->created);
  EXPECT_NE(fresh->handle, *old);
  EXPECT_EQ(pool.bytes(), 2 * impostorTextureBytes(64));
  EXPECT_FALSE(pool.fitsWithoutEviction(64)); // full: held + detached
  // Another cloud, in a later frame: the held texture of cloud 0 (not used in frame 3) may be
  // evicted, the detached one never.
  const auto other = pool.acquire(1, 64, 3);
  ASSERT_TRUE(other);
  EXPECT_EQ(other->evicted, (std::vector<std::size_t>{ 0 }));
  EXPECT_EQ(other->destroyed, (std::vector<ImpostorPool::Handle>{ fresh->handle }));
  EXPECT_EQ(pool.resolutionOf(*old), 64);
  EXPECT_LE(pool.bytes(), pool.capBytes());
  // A third cloud cannot get one: cloud 1 drew this frame, the detached is kept. Nothing changes.
  EXPECT_FALSE(pool.acquire(2, 64, 3));
  EXPECT_EQ(pool.detachedCount(), 1u);
  // Released, it is free: the next acquire of that size reuses it without creating.
  pool.releaseDetached(*old);
  EXPECT_EQ(pool.detachedCount(), 0u);
  EXPECT_EQ(pool.freeCount(), 1u);
  EXPECT_TRUE(pool.fitsWithoutEviction(64));
  const auto reused = pool.acquire(2, 64, 3);
  ASSERT_TRUE(reused);
  EXPECT_FALSE(reused->created);
  EXPECT_EQ(reused->handle, *old);
  EXPECT_FALSE(pool.detach(9)); // holds none
  EXPECT_THROW(pool.fitsWithoutEviction(0), InputError);
}

TEST(ImpostorPool, DetachAndReleaseOverManyFadesStaysWithinTheCap)
{
  // A replacement fade on every capture (the pass's use): detach when the second texture fits,
  // release the detached one a few frames later. The pool never grows past the cap, and after
  // the last release nothing stays detached.
  const std::uint64_t cap = 5 * impostorTextureBytes(64);
  ImpostorPool pool(cap, 100);
  std::vector<std::pair<ImpostorPool::Handle, std::uint64_t>> fading;
  for (std::uint64_t frame = 1; frame <= 400; ++frame)
  {
    const std::size_t cloud = std::size_t(frame * 7 % 6);
    const int res = 32 << (frame % 2);
    if (pool.textureOf(cloud) && pool.fitsWithoutEviction(res))
    {
      fading.emplace_back(*pool.detach(cloud), frame + 3);
    }
    (void)pool.acquire(cloud, res, frame);
    EXPECT_LE(pool.bytes(), cap) << frame;
    for (auto it = fading.begin(); it != fading.end();)
    {
      if (it->second <= frame)
      {
        pool.releaseDetached(it->first);
        it = fading.erase(it);
      }
      else
      {
        ++it;
      }
    }
    EXPECT_EQ(pool.detachedCount(), fading.size());
  }
  for (const auto& [h, f] : fading)
  {
    pool.releaseDetached(h);
  }
  EXPECT_EQ(pool.detachedCount(), 0u);
}
