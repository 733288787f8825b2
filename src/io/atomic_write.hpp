#pragma once
// Whole-file writes that never leave a half-written file under the final name:
// the text goes to "<path>.tmp", is flushed and closed, then renamed over <path>.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace wetmix::io {

// "<path>.tmp": where a file is written before it is renamed to `path`.
std::filesystem::path tmp_path(const std::filesystem::path& path);

// Throws IoError (key "file") when the temporary cannot be written or renamed;
// the temporary is removed then.
void atomic_write_text(const std::filesystem::path& path, const std::string& text);
// Replaces `path` with `temporary` (rename(2), atomic on one file system).
void commit_file(const std::filesystem::path& temporary, const std::filesystem::path& path);

// summary.json: the document indented by 2, one trailing newline, written atomically.
void write_summary_json(const std::filesystem::path& path, const nlohmann::json& summary);
// Parses a JSON file; a syntax error is an IoError with the line of the fault.
nlohmann::json read_json(const std::filesystem::path& path);

}  // namespace wetmix::io
