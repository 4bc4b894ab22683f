#include "freerun/output_dir.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "freerun/input_error.hpp"

namespace freerun {
namespace fs = std::filesystem;

namespace {

std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  std::string t = s.str();
  while (!t.empty() && (t.back() == '\n' || t.back() == ' ')) t.pop_back();
  return t;
}

struct LockHolder {
  long pid = 0;
  std::string host, since;
};

LockHolder parse_lock(const std::string& text) {
  LockHolder h;
  std::istringstream in(text);
  std::string key;
  while (in >> key) {
    if (key == "pid") in >> h.pid;
    else if (key == "host") in >> h.host;
    else if (key == "since") std::getline(in >> std::ws, h.since);
  }
  return h;
}

bool alive_here(const LockHolder& h) {
  if (h.host != host_name() || h.pid <= 0) return true;  // another host: cannot tell, assume alive
  return ::kill(static_cast<pid_t>(h.pid), 0) == 0 || errno == EPERM;
}

std::string now_text() {
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string holder_text(const LockHolder& h) {
  return "pid " + std::to_string(h.pid) + " on " + (h.host.empty() ? "an unknown host" : h.host) +
         (h.since.empty() ? "" : " since " + h.since);
}

fs::path normalised(const std::string& p) {
  fs::path f = fs::path(p).lexically_normal();
  if (f.filename().empty()) f = f.parent_path();  // "dir/" -> "dir"
  return f;
}

}  // namespace

OutputDir::OutputDir(std::string final_path, Mode mode, std::string option)
    : option_(std::move(option)), mode_(mode) {
  const fs::path f = normalised(final_path);
  final_ = f.string();
  if (final_.empty() || final_ == "." || final_ == "/")
    throw InputError("", option_, "an output folder of its own", "\"" + final_path + "\"");
  std::error_code ec;
  if (fs::exists(f, ec) && !fs::is_directory(f, ec))
    throw InputError(final_, option_, "a folder to write (or a path that does not exist yet)", "a file");
  const fs::path parent = f.has_parent_path() ? f.parent_path() : fs::path(".");
  for (fs::path p = parent; !p.empty(); p = p.parent_path()) {
    if (fs::exists(p, ec) && !fs::is_directory(p, ec))
      throw InputError(final_, option_, "a folder path whose parents are folders", p.string() + " is a file");
    if (p == p.parent_path()) break;
  }
  fs::create_directories(parent, ec);
  if (ec) throw InputError(final_, option_, "a folder that can be created", ec.message());
  const std::string hidden = std::string(".").append(f.filename().string());
  lock_ = (parent / (hidden + ".lock")).string();
  const std::string me = "pid " + std::to_string(::getpid()) + "\nhost " + host_name() + "\nsince " + now_text() + "\n";
  for (int attempt = 0; attempt < 2 && !locked_; ++attempt) {
    const int fd = ::open(lock_.c_str(), O_CREAT | O_EXCL | O_WRONLY, 0644);
    if (fd >= 0) {
      const auto n = ::write(fd, me.data(), me.size());
      ::close(fd);
      if (n != static_cast<ssize_t>(me.size()))
        throw InputError(final_, option_, "a writable folder", "the lock file " + lock_ + " could not be written");
      locked_ = true;
      break;
    }
    if (errno != EEXIST)
      throw InputError(final_, option_, "a writable folder", "the lock file " + lock_ + ": " + std::strerror(errno));
    const LockHolder h = parse_lock(read_text(lock_));
    if (alive_here(h) && h.pid > 0)
      throw InputError(final_, option_, "an output folder no other freerun process is writing",
                       "it is being written by " + holder_text(h) + " (lock file " + lock_ + ")");
    std::cerr << "freerun: removing the stale lock " << lock_ << " of " << holder_text(h) << " (no such process)\n";
    fs::remove(lock_, ec);
  }
  if (!locked_) throw InputError(final_, option_, "an output folder no other freerun process is writing", "the lock " + lock_ + " is held");
  try {
    if (mode_ == Mode::staged) {
      // the partial folders of killed writers (the lock is ours, so none is live)
      const std::string prefix = hidden + ".partial-";
      for (const auto& e : fs::directory_iterator(parent))
        if (e.path().filename().string().rfind(prefix, 0) == 0) fs::remove_all(e.path());
      work_ = (parent / (prefix + std::to_string(::getpid()))).string();
      fs::create_directories(work_);
    } else {
      work_ = final_;
      fs::create_directories(work_);
      std::ofstream(fs::path(work_) / incomplete_marker) << "an unfinished write: " << me;
    }
  } catch (const fs::filesystem_error& e) {
    fs::remove(lock_, ec);
    locked_ = false;
    throw InputError(final_, option_, "a writable folder", e.code().message());
  }
}

void OutputDir::commit() {
  if (committed_) return;
  if (mode_ == Mode::in_place) {
    fs::remove(fs::path(work_) / incomplete_marker);
  } else if (fs::exists(final_)) {
    // swap the new folder with the previous one in one step, then remove the previous
    if (::renameat2(AT_FDCWD, work_.c_str(), AT_FDCWD, final_.c_str(), RENAME_EXCHANGE) != 0) {
      const std::string old = work_ + ".old";
      fs::rename(final_, old);
      fs::rename(work_, final_);
      fs::remove_all(old);
    } else {
      fs::remove_all(work_);
    }
  } else {
    fs::rename(work_, final_);
  }
  committed_ = true;
}

OutputDir::~OutputDir() {
  std::error_code ec;
  if (!committed_ && mode_ == Mode::staged && !work_.empty()) fs::remove_all(work_, ec);
  if (locked_) fs::remove(lock_, ec);
}

void require_complete(const std::string& dir, const std::string& what) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  const fs::path m = fs::path(dir) / incomplete_marker;
  if (!fs::exists(m, ec)) return;
  const std::string t = read_text(m);
  throw InputError(dir, "", what + " that its writer finished",
                   "an unfinished write by " + holder_text(parse_lock(t.substr(t.find(':') + 1))) + " (" + m.string() +
                       "); rerun the command that writes it");
}

void check_output_file(const std::string& path, const std::string& option) {
  std::error_code ec;
  const fs::path f = normalised(path);
  if (fs::is_directory(f, ec)) throw InputError(path, option, "a file to write", "a directory");
  for (fs::path p = f.parent_path(); !p.empty(); p = p.parent_path()) {
    if (fs::exists(p, ec) && !fs::is_directory(p, ec))
      throw InputError(path, option, "a file path whose parents are folders", p.string() + " is a file");
    if (p == p.parent_path()) break;
  }
}

}  // namespace freerun
