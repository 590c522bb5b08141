#include "cloudlayer/ImpostorPool.h"

#include <algorithm>
#include <string>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

std::uint64_t impostorTextureBytes(int resolution)
{
  return std::uint64_t(resolution) * std::uint64_t(resolution) * 4u;
}

ImpostorPool::ImpostorPool(std::uint64_t capBytes, int outOfViewFrames)
  : cap(capBytes)
  , outOfView(outOfViewFrames)
{
  if (outOfViewFrames < 1)
  {
    throw InputError("impostor pool: outOfViewFrames: expected >= 1, found " +
      std::to_string(outOfViewFrames));
  }
}

ImpostorPool::Texture* ImpostorPool::find(std::size_t cloud)
{
  for (Texture& t : this->textures)
  {
    if (t.owner && *t.owner == cloud)
    {
      return &t;
    }
  }
  return nullptr;
}

const ImpostorPool::Texture* ImpostorPool::find(std::size_t cloud) const
{
  for (const Texture& t : this->textures)
  {
    if (t.owner && *t.owner == cloud)
    {
      return &t;
    }
  }
  return nullptr;
}

void ImpostorPool::destroyAt(std::size_t index, std::vector<Handle>& destroyed)
{
  destroyed.push_back(this->textures[index].handle);
  this->totalBytes -= impostorTextureBytes(this->textures[index].resolution);
  this->textures.erase(this->textures.begin() + std::ptrdiff_t(index));
}

std::optional<ImpostorPool::Grant> ImpostorPool::acquire(
  std::size_t cloud, int resolution, std::uint64_t frame)
{
  if (resolution < 1)
  {
    throw InputError(
      "impostor pool: resolution: expected >= 1, found " + std::to_string(resolution));
  }
  Grant grant;
  if (Texture* held = this->find(cloud))
  {
    if (held->resolution == resolution)
    {
      held->lastUsed = frame;
      grant.handle = held->handle;
      grant.reused = true;
      return grant;
    }
  }
  // A free texture of that size?
  for (Texture& t : this->textures)
  {
    if (t.isFree() && t.resolution == resolution)
    {
      this->release(cloud);
      t.owner = cloud;
      t.lastUsed = frame;
      grant.handle = t.handle;
      return grant;
    }
  }
  const std::uint64_t need = impostorTextureBytes(resolution);
  // Can it fit at all? What could be freed: free textures, the cloud's own (of another size) and
  // textures held by clouds that did not draw in this frame. If not, nothing changes.
  std::uint64_t freeable = 0;
  for (const Texture& t : this->textures)
  {
    if (t.isFree() || (t.owner && (*t.owner == cloud || t.lastUsed < frame)))
    {
      freeable += impostorTextureBytes(t.resolution);
    }
  }
  if (this->totalBytes - freeable + need > this->cap)
  {
    return std::nullopt;
  }
  // The cloud's own old texture (another size) is given up for the new one.
  this->release(cloud);
  // Free memory until the new texture fits: free textures first (largest first), then the least
  // recently used held texture not used this frame (ties: lower cloud index first).
  while (this->totalBytes + need > this->cap)
  {
    std::optional<std::size_t> victim;
    for (std::size_t i = 0; i < this->textures.size(); ++i)
    {
      const Texture& t = this->textures[i];
      if (t.isFree() && (!victim || t.resolution > this->textures[*victim].resolution))
      {
        victim = i;
      }
    }
    if (!victim)
    {
      for (std::size_t i = 0; i < this->textures.size(); ++i)
      {
        const Texture& t = this->textures[i];
        if (t.owner && t.lastUsed < frame &&
          (!victim || t.lastUsed < this->textures[*victim].lastUsed ||
            (t.lastUsed == this->textures[*victim].lastUsed &&
              *t.owner < *this->textures[*victim].owner)))
        {
          victim = i;
        }
      }
      if (victim)
      {
        grant.evicted.push_back(*this->textures[*victim].owner);
      }
    }
    if (!victim)
    {
      throw RuntimeFailure("impostor pool: accounting inconsistent (nothing left to free)");
    }
    this->destroyAt(*victim, grant.destroyed);
  }
  Texture t;
  t.handle = this->nextHandle++;
  t.resolution = resolution;
  t.owner = cloud;
  t.lastUsed = frame;
  this->textures.push_back(t);
  this->totalBytes += need;
  grant.handle = t.handle;
  grant.created = true;
  return grant;
}

std::optional<ImpostorPool::Handle> ImpostorPool::textureOf(std::size_t cloud) const
{
  const Texture* t = this->find(cloud);
  return t ? std::optional<Handle>(t->handle) : std::nullopt;
}

int ImpostorPool::resolutionOf(Handle handle) const
{
  for (const Texture& t : this->textures)
  {
    if (t.handle == handle)
    {
      return t.resolution;
    }
  }
  return 0;
}

void ImpostorPool::markUsed(std::size_t cloud, std::uint64_t frame)
{
  if (Texture* t = this->find(cloud))
  {
    t->lastUsed = std::max(t->lastUsed, frame);
  }
}

std::vector<std::size_t> ImpostorPool::releaseOutOfView(std::uint64_t frame)
{
  std::vector<std::size_t> released;
  for (Texture& t : this->textures)
  {
    if (t.owner && frame > t.lastUsed && frame - t.lastUsed > std::uint64_t(this->outOfView))
    {
      released.push_back(*t.owner);
      t.owner.reset();
    }
  }
  std::sort(released.begin(), released.end());
  return released;
}

void ImpostorPool::release(std::size_t cloud)
{
  if (Texture* t = this->find(cloud))
  {
    t->owner.reset();
  }
}

void ImpostorPool::removeCloud(std::size_t cloud)
{
  this->release(cloud);
  for (Texture& t : this->textures)
  {
    if (t.owner && *t.owner > cloud)
    {
      t.owner = *t.owner - 1;
    }
  }
}

std::vector<ImpostorPool::Handle> ImpostorPool::clear()
{
  std::vector<Handle> all;
  for (const Texture& t : this->textures)
  {
    all.push_back(t.handle);
  }
  this->textures.clear();
  this->totalBytes = 0;
  return all;
}

std::size_t ImpostorPool::freeCount() const
{
  return std::size_t(std::count_if(
    this->textures.begin(), this->textures.end(), [](const Texture& t) { return t.isFree(); }));
}

bool ImpostorPool::fitsWithoutEviction(int resolution) const
{
  if (resolution < 1)
  {
    throw InputError(
      "impostor pool: resolution: expected >= 1, found " + std::to_string(resolution));
  }
  std::uint64_t kept = 0;
  for (const Texture& t : this->textures)
  {
    if (t.isFree() && t.resolution == resolution)
    {
      return true;
    }
    if (!t.isFree())
    {
      kept += impostorTextureBytes(t.resolution);
    }
  }
  return kept + impostorTextureBytes(resolution) <= this->cap;
}

std::optional<ImpostorPool::Handle> ImpostorPool::detach(std::size_t cloud)
{
  Texture* t = this->find(cloud);
  if (!t)
  {
    return std::nullopt;
  }
  t->owner.reset();
  t->detached = true;
  return t->handle;
}

void ImpostorPool::releaseDetached(Handle handle)
{
  for (Texture& t : this->textures)
  {
    if (t.handle == handle)
    {
      t.detached = false;
    }
  }
}

std::size_t ImpostorPool::detachedCount() const
{
  return std::size_t(std::count_if(
    this->textures.begin(), this->textures.end(), [](const Texture& t) { return t.detached; }));
}

} // namespace cloudlayer
