#pragma once
// The IZB technique (izb_technique.cpp); its declaration (parameters, outputs, studies) and
// registration are in izb_info.cpp.

#include <memory>

#include "framework/shadow/params.h"
#include "framework/shadow/technique.h"

namespace shadowlab::gpu {
class Device;
}

namespace shadowlab::izb {

// Refuses (std::invalid_argument, one sentence) a combination of parameters the IZB never runs;
// no device needed (TechniqueInfo::check). createIzb refuses the same.
void checkIzb(const shadow::ParamSet& params);
// Returns true at 32 spp; refuses what checkIzb refuses of the list layout.
bool requireLinkedFor32(const shadow::ParamSet& params);

// Throws std::invalid_argument (one sentence) for a combination the parameters refuse, and
// std::runtime_error for what the device lacks.
std::unique_ptr<shadow::ShadowTechnique> createIzb(gpu::Device& device,
                                                   const shadow::ParamSet& params);

}  // namespace shadowlab::izb
