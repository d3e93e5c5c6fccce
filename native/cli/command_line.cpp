#include "command_line.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <system_error>

#include <unistd.h>

#include "spheremesh/errors.h"

CommandLine::CommandLine(int argc, char** argv, const std::set<std::string>& valued,
                         const std::set<std::string>& flags) {
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool is_option = arg.size() > 1 && arg[0] == '-' && !std::isdigit(static_cast<unsigned char>(arg[1])) && arg[1] != '.';
    if (!is_option) {
      positional_.push_back(arg);
    } else if (valued.count(arg)) {
      if (i + 1 >= argc) throw UsageError(arg + " needs a value");
      values_[arg] = argv[++i];
    } else if (flags.count(arg)) {
      flags_.insert(arg);
    } else {
      throw UsageError("unknown option " + arg);
    }
  }
}

std::string CommandLine::text(const std::string& name, const std::string& fallback) const {
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

double CommandLine::number(const std::string& name, double fallback) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || *end != '\0' || errno != 0 || !std::isfinite(value)) {
    throw UsageError(name + " needs a number, got '" + it->second + "'");
  }
  return value;
}

int CommandLine::integer(const std::string& name, int fallback) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(it->second.c_str(), &end, 10);
  if (end == it->second.c_str() || *end != '\0' || errno != 0 || value < -2147483647L ||
      value > 2147483647L) {
    throw UsageError(name + " needs a whole number, got '" + it->second + "'");
  }
  return static_cast<int>(value);
}

void CommandLine::require_positional(size_t count, const std::string& names) const {
  if (positional_.size() != count) {
    throw UsageError("expected " + names + " (got " + std::to_string(positional_.size()) + " arguments)");
  }
}

namespace {

// Opens, writes, flushes and closes `path`, checking each: a full disk or a closed pipe is an
// error here, not a short file. Errors name `target`, the file the user asked for.
void write_checked(const std::string& path, const std::string& target, const std::string& text) {
  std::ofstream file(path, std::ios::binary);
  if (!file) throw spheremesh::InputError(target + ": cannot open the file for writing");
  file << text;
  file.close();
  if (!file) throw spheremesh::InputError(target + ": cannot write the file (is the disk full?)");
}

}  // namespace

void write_text_output(const std::string& path, const std::string& text) {
  if (path.empty() || path == "-") {
    std::cout << text << std::flush;
    if (!std::cout) throw spheremesh::InputError("standard output: cannot write the result");
    return;
  }
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (std::filesystem::is_directory(status)) throw spheremesh::InputError(path + ": is a folder, not a file");
  // A pipe or a device (/dev/stdout, /dev/full) cannot be replaced by a rename: written in place.
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    write_checked(path, path, text);
    return;
  }
  // A regular file: written beside the target and renamed over it only once complete, so the
  // target is never left half-written.
  const std::string partial = path + ".partial-" + std::to_string(::getpid());
  try {
    write_checked(partial, path, text);
    std::filesystem::rename(partial, path);
  } catch (const std::filesystem::filesystem_error& failure) {
    std::filesystem::remove(partial, error);
    throw spheremesh::InputError(path + ": cannot replace the file: " + failure.code().message());
  } catch (...) {
    std::filesystem::remove(partial, error);
    throw;
  }
}
