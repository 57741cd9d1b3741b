#include "framework/scene/scene_file.h"

#include <cmath>
#include <fstream>
#include <set>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include "framework/scene/load.h"
#include "framework/scene/procedural.h"
#include "framework/scene/scene_error.h"

namespace shadowlab::scene {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kDegrees = 3.14159265358979323846 / 180.0;

// Typed access to the description with the JSON path of every value, so that each refusal
// names the file and exactly where the problem is ("models[2].transform.scale").
class Reader {
  public:
    explicit Reader(const fs::path& file) : m_file(file) {}

    [[noreturn]] void fail(const std::string& where, const std::string& problem) const {
        refuse(m_file, (where.empty() ? "" : where + ": ") + problem);
    }

    void object(const json& o, const std::string& where,
                std::initializer_list<const char*> keys) const {
        if (!o.is_object()) fail(where, "expected an object");
        for (const auto& [key, value] : o.items()) {
            bool known = false;
            for (const char* k : keys) known = known || key == k;
            if (!known) fail(where, "unknown key '" + key + "'");
        }
    }

    const json* find(const json& o, const char* key) const {
        auto it = o.find(key);
        return it == o.end() ? nullptr : &*it;
    }

    std::string at(const std::string& where, const char* key) const {
        return where.empty() ? key : where + "." + key;
    }

    double number(const json& v, const std::string& where) const {
        if (!v.is_number()) fail(where, "expected a number");
        const double d = v.get<double>();
        if (!std::isfinite(d)) fail(where, "expected a finite number");
        return d;
    }

    double number(const json& o, const char* key, const std::string& where, double fallback) const {
        const json* v = find(o, key);
        return v ? number(*v, at(where, key)) : fallback;
    }

    std::string string(const json& o, const char* key, const std::string& where, bool required,
                       const std::string& fallback = "") const {
        const json* v = find(o, key);
        if (!v) {
            if (required) fail(where, "missing required key '" + std::string(key) + "'");
            return fallback;
        }
        if (!v->is_string()) fail(at(where, key), "expected a string");
        return v->get<std::string>();
    }

    template <int N>
    glm::vec<N, double> vec(const json& v, const std::string& where) const {
        if (!v.is_array() || v.size() != size_t(N))
            fail(where, "expected an array of " + std::to_string(N) + " numbers");
        glm::vec<N, double> out;
        for (int i = 0; i < N; ++i)
            out[i] = number(v[size_t(i)], where + "[" + std::to_string(i) + "]");
        return out;
    }

    glm::dvec3 vec3(const json& o, const char* key, const std::string& where, bool required,
                    glm::dvec3 fallback = glm::dvec3(0.0)) const {
        const json* v = find(o, key);
        if (!v) {
            if (required) fail(where, "missing required key '" + std::string(key) + "'");
            return fallback;
        }
        return vec<3>(*v, at(where, key));
    }

    glm::dvec3 direction(const json& o, const char* key, const std::string& where) const {
        const glm::dvec3 d = vec3(o, key, where, true);
        if (glm::length(d) <= 1e-12) fail(at(where, key), "the direction is zero");
        return glm::normalize(d);
    }

    const json& array(const json& v, const std::string& where) const {
        if (!v.is_array()) fail(where, "expected an array");
        return v;
    }

    glm::dmat4 transform(const json& o, const std::string& where) const {
        object(o, where, {"translate", "rotate", "scale", "matrix"});
        if (const json* m = find(o, "matrix")) {
            if (o.size() != 1)
                fail(where, "'matrix' cannot be combined with translate/rotate/scale");
            if (!m->is_array() || m->size() != 16) fail(at(where, "matrix"), "expected 16 numbers");
            double v[16];
            for (size_t i = 0; i < 16; ++i)
                v[i] = number((*m)[i], at(where, "matrix") + "[" + std::to_string(i) + "]");
            return glm::make_mat4(v);
        }
        glm::dmat4 t(1.0), r(1.0), s(1.0);
        t[3] = glm::dvec4(vec3(o, "translate", where, false), 1.0);
        if (const json* rot = find(o, "rotate")) {
            const std::string rw = at(where, "rotate");
            object(*rot, rw, {"axis", "degrees", "quaternion"});
            if (const json* q = find(*rot, "quaternion")) {
                if (rot->size() != 1) fail(rw, "'quaternion' cannot be combined with axis/degrees");
                const glm::dvec4 v = vec<4>(*q, at(rw, "quaternion"));
                if (glm::length(v) <= 1e-12) fail(at(rw, "quaternion"), "the quaternion is zero");
                r = glm::dmat4(glm::mat3_cast(glm::normalize(glm::dquat(v.w, v.x, v.y, v.z))));
            } else {
                const glm::dvec3 axis = direction(*rot, "axis", rw);
                const double deg = number(*rot, "degrees", rw, 0.0);
                r = glm::dmat4(glm::mat3_cast(glm::angleAxis(deg * kDegrees, axis)));
            }
        }
        if (const json* sc = find(o, "scale")) {
            const glm::dvec3 v = sc->is_number() ? glm::dvec3(number(*sc, at(where, "scale")))
                                                 : vec<3>(*sc, at(where, "scale"));
            if (v.x == 0.0 || v.y == 0.0 || v.z == 0.0) fail(at(where, "scale"), "a scale is zero");
            s = glm::dmat4(glm::dmat3(v.x, 0, 0, 0, v.y, 0, 0, 0, v.z));
        }
        return t * r * s;
    }

    view::Camera camera(const json& o, const std::string& where) const {
        object(o, where, {"position", "target", "forward", "up", "fovY", "near", "far"});
        view::Camera c;
        c.position = vec3(o, "position", where, true);
        const bool hasTarget = find(o, "target") != nullptr,
                   hasForward = find(o, "forward") != nullptr;
        if (hasTarget == hasForward) fail(where, "give exactly one of 'target' and 'forward'");
        glm::dvec3 f = hasForward ? vec3(o, "forward", where, true)
                                  : vec3(o, "target", where, true) - c.position;
        if (glm::length(f) <= 1e-12) fail(where, "the camera looks nowhere (target at position)");
        f = glm::normalize(f);
        glm::dvec3 up = vec3(o, "up", where, false, glm::dvec3(0, 1, 0));
        up -= f * glm::dot(up, f);
        if (glm::length(up) <= 1e-9) fail(at(where, "up"), "up is parallel to the view direction");
        c.forward = glm::vec3(f);
        c.up = glm::vec3(glm::normalize(up));
        const double fov = number(o, "fovY", where, double(c.fovY) / kDegrees);
        if (fov <= 0.0 || fov >= 180.0) fail(at(where, "fovY"), "must be in (0, 180) degrees");
        c.fovY = float(fov * kDegrees);
        c.nearPlane = float(number(o, "near", where, c.nearPlane));
        c.farPlane = float(number(o, "far", where, c.farPlane));
        if (!(c.nearPlane > 0.0f && c.farPlane > c.nearPlane)) fail(where, "need 0 < near < far");
        return c;
    }

    view::Light light(const json& o, const std::string& where) const {
        object(o, where, {"type", "direction", "position", "coneAngle", "color", "intensity"});
        view::Light l;
        const std::string type = string(o, "type", where, true);
        if (type == "directional") {
            l.type = view::LightType::Directional;
            if (find(o, "position") || find(o, "coneAngle"))
                fail(where, "a directional light has no position or coneAngle");
        } else if (type == "spot") {
            l.type = view::LightType::Spot;
            l.position = vec3(o, "position", where, true);
            const double cone = number(o, "coneAngle", where, 30.0);
            if (cone <= 0.0 || cone >= 90.0)
                fail(at(where, "coneAngle"), "must be in (0, 90) degrees");
            l.coneAngle = float(cone * kDegrees);
        } else {
            fail(at(where, "type"), "unknown light type '" + type + "' (directional or spot)");
        }
        l.direction = glm::vec3(direction(o, "direction", where));
        l.color = glm::vec3(vec3(o, "color", where, false, glm::dvec3(1.0)));
        l.intensity = float(number(o, "intensity", where, l.intensity));
        return l;
    }

  private:
    const fs::path& m_file;
};

// Applies a placement to generated geometry (in double), as loadModel does for files.
void place(Scene& part, const glm::dmat4& m, const glm::dvec3& origin) {
    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(m)));
    const bool mirrored = glm::determinant(glm::dmat3(m)) < 0.0;
    for (Mesh& mesh : part.meshes) {
        for (glm::vec3& p : mesh.positions)
            p = glm::vec3(glm::dvec3(m * glm::dvec4(p, 1.0)) - origin);
        for (glm::vec3& n : mesh.normals)
            n = glm::vec3(glm::normalize(normalMatrix * glm::dvec3(n)));
        if (mirrored)
            for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
                std::swap(mesh.indices[t + 1], mesh.indices[t + 2]);
    }
    part.origin = origin;
}

// Makes BLEND materials (or, with `every`, all alpha-tested ones) opaque, dropping what only the
// alpha test used: their textures' references and their meshes' UVs (scene.h: UVs only on
// alpha-tested textured meshes). Unused textures stay in Scene::alphaTextures; none is uploaded.
void makeOpaque(Scene& s, bool every) {
    for (Material& m : s.materials) {
        if (m.alphaMode == AlphaMode::Blend || (every && m.alphaMode == AlphaMode::Mask)) {
            m.alphaMode = AlphaMode::Opaque;
            m.alphaTexture = -1;
        }
    }
    for (Mesh& mesh : s.meshes)
        if (mesh.material < s.materials.size() && !alphaTested(s.materials[mesh.material]) &&
            s.materials[mesh.material].colorTexture < 0)
            mesh.uvs.clear();
}

}  // namespace

Scene parseSceneDescription(const json& root, const fs::path& file, const fs::path& baseDir,
                            const LoadOptions& options) {
    const Reader r(file);
    r.object(root, "",
             {"name", "origin", "alpha", "ground", "models", "procedural", "camera", "lights",
              "animation"});
    const std::string alpha = r.string(root, "alpha", "", false, "test");
    if (alpha != "test" && alpha != "opaque")
        r.fail("alpha", "is '" + alpha + "'; it must be \"test\" or \"opaque\"");
    Scene scene;
    scene.name = r.string(root, "name", "", false, file.stem().string());
    scene.origin = r.vec3(root, "origin", "", false);
    if (const json* g = r.find(root, "ground")) {
        if (!g->is_boolean()) r.fail("ground", "expected true or false");
        scene.ground = g->get<bool>();
    }
    scene.materials.assign(1, defaultMaterial());
    std::map<std::string, std::pair<int, int>> objects;  // name -> first mesh, mesh count
    auto addObject = [&](Scene&& part, const std::string& name, const std::string& where) {
        const int first = int(scene.meshes.size());
        const int count = int(part.meshes.size());
        appendScene(scene, std::move(part));
        if (!name.empty() && !objects.emplace(name, std::make_pair(first, count)).second)
            r.fail(where, "the object name '" + name + "' is used twice");
    };

    if (const json* models = r.find(root, "models")) {
        for (size_t i = 0; i < r.array(*models, "models").size(); ++i) {
            const std::string where = "models[" + std::to_string(i) + "]";
            const json& m = (*models)[i];
            r.object(m, where, {"path", "name", "transform", "blend"});
            const fs::path path = r.string(m, "path", where, true);
            ModelPlacement placement;
            placement.origin = scene.origin;
            if (const json* t = r.find(m, "transform"))
                placement.transform = r.transform(*t, where + ".transform");
            Scene part;
            try {
                part = loadModel(path.is_absolute() ? path : baseDir / path, placement, options);
            } catch (const SceneError& e) {
                // Keep one sentence naming both files: "scene.json: models[0]: x.glb: ...".
                throw SceneError(file.filename().string() + ": " + where + ": " + e.what());
            }
            // BLEND materials cast alpha-tested shadows (scene.h's AlphaMode) unless asked not to.
            const std::string blend = r.string(m, "blend", where, false, "mask");
            if (blend != "mask" && blend != "opaque")
                r.fail(where + ".blend", "is '" + blend + "'; it must be \"mask\" or \"opaque\"");
            if (blend == "opaque") makeOpaque(part, false);
            addObject(std::move(part), r.string(m, "name", where, false), where);
        }
    }
    if (const json* procs = r.find(root, "procedural")) {
        for (size_t i = 0; i < r.array(*procs, "procedural").size(); ++i) {
            const std::string where = "procedural[" + std::to_string(i) + "]";
            const json& p = (*procs)[i];
            r.object(
                p, where,
                {"type", "name", "seed", "triangles", "size", "count", "thickness", "transform"});
            ProceduralParams params;
            auto nonNegativeInt = [&](const char* key, double fallback) {
                const double v = r.number(p, key, where, fallback);
                if (v < 0.0 || v != std::floor(v) || v > 1e9)
                    r.fail(r.at(where, key), "expected a non-negative integer");
                return v;
            };
            params.seed = uint32_t(nonNegativeInt("seed", 1));
            params.triangleBudget = size_t(nonNegativeInt("triangles", 0));
            params.count = int(nonNegativeInt("count", 0));
            params.size = float(r.number(p, "size", where, 0.0));
            params.thickness = float(r.number(p, "thickness", where, 0.0));
            if (params.size < 0.0f || params.thickness < 0.0f)
                r.fail(where, "size and thickness must be >= 0");
            Scene part = makeProcedural(r.string(p, "type", where, true), params,
                                        file.filename().string() + ": " + where);
            glm::dmat4 m(1.0);
            if (const json* t = r.find(p, "transform")) m = r.transform(*t, where + ".transform");
            place(part, m, scene.origin);
            addObject(std::move(part), r.string(p, "name", where, false), where);
        }
    }
    if (scene.triangleCount() == 0)
        refuse(file, "it describes no triangles (no models or procedural objects)");

    if (const json* c = r.find(root, "camera")) scene.camera = r.camera(*c, "camera");
    if (const json* lights = r.find(root, "lights"))
        for (size_t i = 0; i < r.array(*lights, "lights").size(); ++i)
            scene.lights.push_back(r.light((*lights)[i], "lights[" + std::to_string(i) + "]"));
    if (const json* a = r.find(root, "animation")) {
        r.object(*a, "animation", {"cameraPath", "lightRotationSpeed", "movingObject"});
        Animation anim;
        if (const json* path = r.find(*a, "cameraPath"))
            for (size_t i = 0; i < r.array(*path, "animation.cameraPath").size(); ++i)
                anim.cameraPath.push_back(
                    r.camera((*path)[i], "animation.cameraPath[" + std::to_string(i) + "]"));
        anim.lightRotationSpeed =
            float(r.number(*a, "lightRotationSpeed", "animation", 0.0) * kDegrees);
        if (const json* mo = r.find(*a, "movingObject")) {
            const std::string where = "animation.movingObject";
            r.object(*mo, where, {"object", "axis"});
            const std::string name = r.string(*mo, "object", where, true);
            auto it = objects.find(name);
            if (it == objects.end())
                r.fail(r.at(where, "object"),
                       "no model or procedural object is named '" + name + "'");
            anim.movingMesh = it->second.first;
            anim.movingMeshCount = it->second.second;
            anim.movingAxis = glm::vec3(r.vec3(*mo, "axis", where, true));
        }
        scene.animation = std::move(anim);
    }
    if (alpha == "opaque") makeOpaque(scene, true);
    return scene;
}

Scene loadSceneFile(const fs::path& file, const LoadOptions& options) {
    std::error_code ec;
    if (!fs::is_regular_file(file, ec))
        refuse(file, "the file does not exist (" + file.string() + ")");
    std::ifstream in(file, std::ios::binary);
    if (!in) refuse(file, "the file cannot be opened");
    json root;
    try {
        root = json::parse(in);
    } catch (const json::exception& e) {
        refuse(file, std::string("the file is not valid JSON (") + e.what() + ")");
    }
    return parseSceneDescription(root, file, file.parent_path(), options);
}

}  // namespace shadowlab::scene
