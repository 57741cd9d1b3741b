#pragma once
// Checks that a URI referenced by a model file stays inside the model's folder. Models are
// untrusted input: a buffer or image URI must not read arbitrary files on the machine.

#include <optional>
#include <string>

namespace shadowlab::scene {

// Percent-decodes a URI (%2e%2e -> ..), as tinygltf does before opening the file.
std::string percentDecode(const std::string& uri);

bool isDataUri(const std::string& uri);

// Returns a reason (sentence fragment) if `uri` is not a data: URI and is absolute, has a
// scheme, or uses `..` to leave the folder it is relative to; std::nullopt if it is acceptable.
std::optional<std::string> uriEscapeReason(const std::string& uri);

}  // namespace shadowlab::scene
