#pragma once
// Writing outputs without ever leaving a half-written file: write to a temporary
// file in the same folder, then rename it over the target.
#include <functional>
#include <string>

namespace stenomap {

// A temporary path next to `target` that keeps its extension (".nii.gz" included),
// so that extension-driven writers (ITK) pick the same format.
std::string temporary_sibling(const std::string& target);

// Calls write(tmp) and renames tmp to target; removes tmp if write throws.
void write_atomically(const std::string& target, const std::function<void(const std::string& tmp)>& write);

// Writes text to target atomically.
void write_text_atomically(const std::string& target, const std::string& text);

// Creates the folder (and parents); an error naming the path if that fails.
void ensure_directory(const std::string& dir);

// The extension of a path, lower case, with double extensions like ".nii.gz" kept whole.
std::string full_extension(const std::string& path);

}  // namespace stenomap
