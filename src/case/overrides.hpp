#pragma once
// --set PATH=VALUE overrides, applied to the parsed TOML tree before validation (internal).

#include <toml++/toml.h>

#include <string>
#include <vector>

namespace wetmix::casefile {

// TEXT as a TOML basic string (quotes and backslashes escaped): a key or a string value.
std::string toml_quoted(const std::string& text);

// Applies each "PATH=VALUE" in order. Array entries are named by their `name` (interactions by
// "a-b" of their materials, either order) or by their index. VALUE is parsed as a TOML value; a
// bare word becomes a string. Nodes it creates carry the source path "--set PATH", so the
// validation names the override instead of a line. Throws InputError.
void apply_overrides(toml::table& root, const std::vector<std::string>& overrides,
                     const std::string& file);

// Moves VALUE (a node of another document, with its source region for messages) to PATH,
// resolved as for apply_overrides. Throws InputError naming FILE and PATH.
void apply_override_node(toml::table& root, const std::string& path, toml::node&& value,
                         const std::string& file);

}  // namespace wetmix::casefile
