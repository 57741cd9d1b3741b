#pragma once
// Techniques register by name with one line in their own .cpp:
//   SHADOWLAB_REGISTER_TECHNIQUE(kInfo);
// where kInfo is a TechniqueInfo. The command line, the viewer and the reports enumerate the
// registry, so adding a technique needs no edit anywhere else. Techniques are linked whole
// (see techniques/CMakeLists.txt) so their registration objects are never dropped.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "framework/shadow/params.h"
#include "framework/shadow/study.h"
#include "framework/shadow/technique.h"

namespace shadowlab::shadow {

// One output a technique declares: a counter (ShadowTechnique::counters) or a debug image
// (TechniqueOutput::debugImages). A name with a '*' is a family (lists_len_*, cascade*_far).
// `when`: the assignments under which it is produced ("izb.stats=true"); empty: always. The
// conformance suite checks that each appears under its `when` and that nothing undeclared does.
// A counter named `*_overflows` counts work the frame had to leave out (a full buffer): above 0,
// the comparison report marks the run incomplete.
struct OutputDecl {
    enum class Kind { Counter, DebugImage };
    // A debug image's pixels: one per image pixel (its background is the frame's), or one per
    // texel of a light-space grid (no background).
    enum class Space { Pixels, LightTexels };
    Kind kind = Kind::Counter;
    std::string name, unit, help;
    std::vector<std::string> when;
    Space space = Space::Pixels;

    static OutputDecl counter(std::string name, std::string unit, std::string help,
                              std::vector<std::string> when = {}) {
        return {Kind::Counter, std::move(name), std::move(unit), std::move(help), std::move(when)};
    }
    static OutputDecl image(std::string name, std::string unit, std::string help,
                            std::vector<std::string> when = {}) {
        return {Kind::DebugImage, std::move(name), std::move(unit), std::move(help),
                std::move(when)};
    }
    static OutputDecl lightImage(std::string name, std::string unit, std::string help,
                                 std::vector<std::string> when = {}) {
        return {Kind::DebugImage, std::move(name), std::move(unit),
                std::move(help),  std::move(when), Space::LightTexels};
    }
    // Does `produced` (a counter's or an image's name) fall under this declaration?
    bool matches(const std::string& produced) const;
};

struct TechniqueInfo {
    std::string name;  // lower-case, no dots: the prefix of its qualified parameter names
    std::string description;
    std::vector<ParamDecl> params;
    std::function<std::unique_ptr<ShadowTechnique>(gpu::Device&, const ParamSet&)> create;
    std::vector<OutputDecl> outputs;  // its counters and debug images
    std::vector<StudyDecl> studies;   // the report's checks of its claims (study.h)
    // Refuses, with std::invalid_argument and one sentence, a combination of parameters the
    // technique never runs on any device, so that commands refuse it before any GPU work
    // (Registry::check). `create` refuses the same (and what a device lacks, with
    // std::runtime_error); the conformance suite checks that the two agree. Empty: none.
    std::function<void(const ParamSet&)> check;
};

class Registry {
  public:
    static Registry& instance();
    // Throws std::logic_error for a duplicate or malformed name: registration bugs surface at
    // start-up.
    bool add(TechniqueInfo info);
    const TechniqueInfo* find(const std::string& name) const;
    // Throws std::invalid_argument naming the unknown technique and the known ones.
    const TechniqueInfo& get(const std::string& name) const;
    std::vector<const TechniqueInfo*> all() const;  // sorted by name
    void remove(const std::string& name);           // tests only

    ParamSet defaults(const std::string& name) const { return ParamSet(name, get(name).params); }
    // The technique's own check (TechniqueInfo::check) of `params`, which needs no device.
    void check(const ParamSet& params) const;

  private:
    std::vector<TechniqueInfo> m_techniques;
};

// The technique every other is measured against (the comparison's same-samples reference and
// truth): never a contender in a sweep or a Pareto front.
inline constexpr const char* kJudgeTechnique = "reference";

// Not a technique: the frame without shadows (visibility 1 everywhere), which the command line
// and the viewer accept where they take a technique's name. It has no parameters.
inline constexpr const char* kUnshadowed = "none";

// Human-readable listing of every technique with its parameters, defaults and ranges.
std::string describeTechniques();

// Whether debug image `image` of registered technique `technique` has a pixel per image pixel
// (OutputDecl::Space::Pixels, so the frame's background applies to it); true when undeclared.
bool debugImagePerPixel(const std::string& technique, const std::string& image);

}  // namespace shadowlab::shadow

#define SHADOWLAB_REGISTER_TECHNIQUE_CAT2(a, b) a##b
#define SHADOWLAB_REGISTER_TECHNIQUE_CAT(a, b) SHADOWLAB_REGISTER_TECHNIQUE_CAT2(a, b)
#define SHADOWLAB_REGISTER_TECHNIQUE(info)                                                        \
    [[maybe_unused]] static const bool SHADOWLAB_REGISTER_TECHNIQUE_CAT(kRegistered_, __LINE__) = \
        ::shadowlab::shadow::Registry::instance().add(info)
