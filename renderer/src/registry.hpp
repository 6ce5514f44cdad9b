#pragma once
// Factories of the renderer backends, one per file, listed in renderer.cpp.
#include "mapsim/renderer/render.hpp"

namespace mapsim {

std::unique_ptr<Renderer> make_embree_renderer(const Scene& scene);
std::unique_ptr<Renderer> make_osmesa_renderer(const Scene& scene);

}  // namespace mapsim
