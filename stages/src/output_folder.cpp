// Output folders that hold one run's files (output_folder.hpp).
#include "sedrock/stages/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <vector>

#include <nlohmann/json.hpp>

#include "sedrock/dem/atomic_file.hpp"
#include "sedrock/dem/errors.hpp"

namespace sedrock::app {
namespace fs = std::filesystem;
namespace {

struct Taken {
  int lock_fd = -1;  // the flock'd .sedrock-lock, open until release_output_folders or the process ends
  bool resume = false;
  bool finished = false;
  fs::file_time_type started;
  std::set<std::string> earlier;  // the entries the folder held when this run took it
};

std::mutex g_mutex;
std::map<std::string, Taken> g_taken;  // by absolute path
std::string g_app = "sedrock";
bool g_atexit = false;

bool ours(const std::string& name) {
  return name == kManifestName || name == kLockName || name == ".sedrock-write-test" ||
         (name.size() > 4 && name.compare(name.size() - 4, 4, ".tmp") == 0 && name.find(kManifestName) == 0);
}

/// The folder's own entries (files and folders directly in it), less the manifest and the lock.
std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> e;
  std::error_code ec;
  for (const auto& d : fs::directory_iterator(dir, ec)) {
    const std::string n = d.path().filename().string();
    if (!ours(n)) e.insert(n);
  }
  return e;
}

std::string now_iso() {
  const std::time_t t = std::time(nullptr);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return b;
}

void write_manifest(const fs::path& dir, bool complete, const std::set<std::string>& files) {
  nlohmann::ordered_json j{{"writer", g_app}, {"pid", long(getpid())}, {"complete", complete}, {"written", now_iso()},
                           {"files", std::vector<std::string>(files.begin(), files.end())}};
  dem::write_file_atomic((dir / kManifestName).string(), j.dump(2) + "\n");
}

/// Finish every folder whose run completed (files written after the summary join its manifest);
/// errors are ignored: at exit, or on release, there is nothing more to do about them.
void finish_all_at_exit() {
  std::vector<std::string> dirs;
  {
    std::lock_guard<std::mutex> l(g_mutex);
    for (const auto& [d, t] : g_taken)
      if (t.finished) dirs.push_back(d);
  }
  for (const auto& d : dirs) {
    try {
      finish_output_folder(d);
    } catch (...) {
    }
  }
}

[[noreturn]] void refuse(const std::string& dir, const std::string& why) {
  throw dem::InputError("'--out' " + dir + ": " + why);
}

}  // namespace

void set_output_app_name(const std::string& name) { g_app = name; }

void check_output_path(const std::string& dir) {
  if (dir.empty()) throw dem::InputError("'--out' must not be empty");
  std::error_code ec;
  fs::path p = fs::absolute(dir, ec).lexically_normal();
  if (fs::exists(p, ec)) {
    if (!fs::is_directory(p, ec)) refuse(dir, "exists and is not a folder");
  } else {
    fs::path up = p.parent_path();
    while (!up.empty() && !fs::exists(up, ec) && up != up.parent_path()) up = up.parent_path();
    if (!fs::is_directory(up, ec))
      refuse(dir, "cannot be created: '" + up.string() + "' is a file, not a folder");
    p = up;
  }
  if (::access(p.c_str(), W_OK) != 0) refuse(dir, "cannot be written: '" + p.string() + "' is not writable");
}

void take_output_folder(const std::string& dir, bool resume) {
  if (dir.empty()) throw dem::InputError("'--out' must not be empty");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) refuse(dir, "cannot create the output folder");
  const std::string key = fs::absolute(dir).lexically_normal().string();
  std::lock_guard<std::mutex> l(g_mutex);
  if (g_taken.count(key)) return;
  // Writable now, not at the first checkpoint or after all the work.
  const fs::path p(dir);
  {
    std::ofstream f(p / ".sedrock-write-test");
    if (!f || !(f << "probe") || !f.flush()) refuse(dir, "cannot write in the output folder");
  }
  fs::remove(p / ".sedrock-write-test", ec);
  // The lock: held for the life of this process (an app), or until release_output_folders (a
  // library caller that runs several stages into folders of its own, the Python module).
  const int fd = ::open((p / kLockName).c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) refuse(dir, "cannot create its lock file " + std::string(kLockName));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    std::string who;
    std::ifstream m(p / kManifestName);
    try {
      const auto j = nlohmann::json::parse(m);
      who = " (" + j.value("writer", std::string("?")) + ", pid " + std::to_string(j.value("pid", 0L)) + ")";
    } catch (...) {
    }
    ::close(fd);
    refuse(dir, "another sedrock run is writing into this folder" + who + "; wait for it or choose another folder");
  }
  Taken t;
  t.lock_fd = fd;
  t.resume = resume;
  t.earlier = entries(p);
  if (!resume && !t.earlier.empty()) {
    if (!fs::exists(p / kManifestName))
      refuse(dir, "the folder holds files (e.g. '" + *t.earlier.begin() + "') and is not a sedrock run's folder (no " +
                      kManifestName + "); choose a new or empty folder");
    nlohmann::json j;
    try {
      std::ifstream m(p / kManifestName);
      j = nlohmann::json::parse(m);
    } catch (const std::exception& e) {
      refuse(dir, std::string("its manifest ") + kManifestName + " cannot be read (" + e.what() + "); move the folder away");
    }
    // One run a folder: another app's results are not this run's to replace (the files of a
    // sedrock-diagenesis run are the inputs of a sedrock-flow run, not its leftovers).
    const std::string writer = j.value("writer", std::string());
    if (writer != g_app)
      refuse(dir, "the folder holds the files of a " + (writer.empty() ? std::string("different") : writer) +
                      " run, not a " + g_app + " run's; choose another folder (one run a folder)");
    if (j.value("complete", false)) {
      std::set<std::string> listed;
      for (const auto& f : j.value("files", nlohmann::json::array())) listed.insert(f.get<std::string>());
      for (const auto& e : t.earlier)
        if (!listed.count(e))
          refuse(dir, "'" + e + "' is not one of the earlier run's files (its manifest " + kManifestName +
                          " does not list it); move it away or choose another folder");
    }
    // An unfinished run's manifest: the folder was locked while it wrote, so all it holds is its.
  }
  write_manifest(p, false, t.earlier);
  // "Written by this run" is "modified at or after this manifest": the file system's own clock,
  // whose coarse ticks can lag the process clock by milliseconds.
  t.started = fs::last_write_time(p / kManifestName, ec);
  if (ec) refuse(dir, std::string("cannot read back its manifest ") + kManifestName);
  g_taken.emplace(key, std::move(t));
  if (!g_atexit) {
    std::atexit(finish_all_at_exit);
    g_atexit = true;
  }
}

void finish_output_folder(const std::string& dir) {
  const std::string key = fs::absolute(dir).lexically_normal().string();
  std::lock_guard<std::mutex> l(g_mutex);
  auto it = g_taken.find(key);
  if (it == g_taken.end()) return;  // a folder this process did not take (a library caller's)
  Taken& t = it->second;
  const fs::path p(dir);
  if (!t.resume) {
    std::vector<std::string> removed;
    for (const auto& e : t.earlier) {
      std::error_code ec;
      const fs::path f = p / e;
      if (!fs::exists(f, ec)) continue;
      if (fs::last_write_time(f, ec) >= t.started) continue;  // written (again) by this run
      fs::remove_all(f, ec);
      if (!ec) removed.push_back(e);
    }
    if (!removed.empty()) {
      std::cerr << "note: removed " << removed.size() << " file(s) of the earlier run in " << dir
                << " that this run did not write again (its manifest listed them):";
      for (std::size_t k = 0; k < removed.size() && k < 8; ++k) std::cerr << " " << removed[k];
      if (removed.size() > 8) std::cerr << " ...";
      std::cerr << "\n";
    }
    t.earlier.clear();
  }
  t.finished = true;
  write_manifest(p, true, entries(p));
}

void release_output_folders() {
  finish_all_at_exit();
  std::lock_guard<std::mutex> l(g_mutex);
  for (auto& [d, t] : g_taken)
    if (t.lock_fd >= 0) ::close(t.lock_fd);  // closing the descriptor releases the flock
  g_taken.clear();
}

}  // namespace sedrock::app
