#include "cloudlayer/CloudPassCounters.h"

namespace cloudlayer
{

std::array<std::pair<std::string_view, double>, 10> CloudPassCounters::fields() const
{
  return { {
    { "impostors_drawn", double(this->impostors_drawn) },
    { "splat_clouds", double(this->splat_clouds) },
    { "split_clouds", double(this->split_clouds) },
    { "impostors_regenerated", double(this->impostors_regenerated) },
    { "particles_splatted", double(this->particles_splatted) },
    { "texture_bytes", double(this->texture_bytes) },
    { "sorts", double(this->sorts) },
    { "reshades", double(this->reshades) },
    { "cloud_pass_ms", this->cloud_pass_ms },
    { "shading_ms", this->shading_ms },
  } };
}

} // namespace cloudlayer
