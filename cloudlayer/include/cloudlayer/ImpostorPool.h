#pragma once
// The impostor texture pool's accounting (DESIGN.md §2 "Impostors"; SkyWorks): square textures
// by size (RGBA, 4 bytes per texel), a memory cap in bytes, and who holds which. Pure: it hands
// out handles and says which textures to create and to destroy; integration/ maps the handles to
// GL textures.
//  - A cloud asks for a texture of a size (acquire). It keeps the one it has when the size
//    matches; otherwise its old texture returns to the free list and it takes a free one of that
//    size, or a new one when the cap allows, or else the pool frees memory: free textures first
//    (destroyed, largest first), then the least recently used texture held by another cloud that
//    was not used in this frame (evicted: that cloud loses its impostor). When nothing more can be
//    freed the request fails (the caller draws that cloud another way).
//  - A cloud marks its texture used each frame it is drawn (markUsed); one not used for
//    `outOfViewFrames` frames (SkyWorks: 100) returns its texture to the free list
//    (releaseOutOfView).
//  - A cloud whose impostor is being replaced keeps its old texture for the cross-fade
//    (ImpostorReplacementFade.h): detach takes the texture from the cloud (the cloud's next
//    acquire gets another one) but keeps it allocated, neither free nor evictable, until
//    releaseDetached returns it to the free list. fitsWithoutEviction says whether a second
//    texture can be had without taking another cloud's.
// The pool's bytes (held, detached and free together) never exceed the cap.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace cloudlayer
{

/// SkyWorks: a cloud out of view this many frames returns its texture.
inline constexpr int DEFAULT_OUT_OF_VIEW_FRAMES = 100;

/// Bytes of one RGBA8 texture of side `resolution`.
std::uint64_t impostorTextureBytes(int resolution);

class ImpostorPool
{
public:
  using Handle = std::uint32_t;

  /// What acquire did.
  struct Grant
  {
    Handle handle = 0;
    bool created = false;             ///< a new texture: the caller creates it (resolution^2)
    bool reused = false;              ///< the cloud already held it at this size
    std::vector<Handle> destroyed;    ///< textures to delete now
    std::vector<std::size_t> evicted; ///< clouds that lost their texture (and impostor)
  };

  /// Throws InputError for outOfViewFrames < 1.
  ImpostorPool(std::uint64_t capBytes, int outOfViewFrames = DEFAULT_OUT_OF_VIEW_FRAMES);

  /// A texture of side `resolution` (>= 1) for `cloud` in `frame` (frames increase). Empty when
  /// it cannot be had within the cap (the clouds that drew in this frame hold too much); then
  /// nothing changed. Throws InputError for a resolution < 1.
  std::optional<Grant> acquire(std::size_t cloud, int resolution, std::uint64_t frame);
  /// The handle `cloud` holds, if any.
  std::optional<Handle> textureOf(std::size_t cloud) const;
  /// The side of texture `handle` (0 for an unknown handle).
  int resolutionOf(Handle handle) const;
  /// `cloud` drew its texture in `frame` (no effect for a cloud holding none).
  void markUsed(std::size_t cloud, std::uint64_t frame);
  /// Clouds whose texture was last used more than outOfViewFrames before `frame`: their textures
  /// return to the free list. Returns those clouds.
  std::vector<std::size_t> releaseOutOfView(std::uint64_t frame);
  /// `cloud` gives its texture back to the free list (no effect if it holds none).
  void release(std::size_t cloud);
  /// `cloud` leaves the scene: its texture returns to the free list and every cloud after it
  /// is renumbered one lower (as when erasing it from a vector of clouds).
  void removeCloud(std::size_t cloud);
  /// Whether acquire(·, resolution, ·) can be served for a cloud that keeps what it holds, without
  /// evicting any cloud: a free texture of that size exists, or the held and detached bytes plus
  /// one texture of that size fit in the cap (free textures of other sizes can be destroyed).
  /// Throws InputError for a resolution < 1.
  bool fitsWithoutEviction(int resolution) const;
  /// `cloud`'s texture is kept apart for a fade (see above): returns its handle, empty when the
  /// cloud holds none. The cloud then holds none.
  std::optional<Handle> detach(std::size_t cloud);
  /// A detached texture returns to the free list (no effect for a handle that is not detached).
  void releaseDetached(Handle handle);
  std::size_t detachedCount() const;

  /// Forget everything; returns every handle (to delete).
  std::vector<Handle> clear();

  std::uint64_t bytes() const { return this->totalBytes; }
  std::uint64_t capBytes() const { return this->cap; }
  std::size_t textureCount() const { return this->textures.size(); }
  std::size_t freeCount() const;

private:
  struct Texture
  {
    Handle handle = 0;
    int resolution = 0;
    std::optional<std::size_t> owner;
    std::uint64_t lastUsed = 0;
    bool detached = false; ///< kept for a fade: neither held by a cloud nor free
    bool isFree() const { return !this->owner && !this->detached; }
  };
  std::vector<Texture> textures;
  std::uint64_t cap = 0;
  std::uint64_t totalBytes = 0;
  int outOfView = DEFAULT_OUT_OF_VIEW_FRAMES;
  Handle nextHandle = 1;

  Texture* find(std::size_t cloud);
  const Texture* find(std::size_t cloud) const;
  void destroyAt(std::size_t index, std::vector<Handle>& destroyed);
};

} // namespace cloudlayer
