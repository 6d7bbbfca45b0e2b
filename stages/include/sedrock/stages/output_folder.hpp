// One run's files in one folder (issue 21, class 6): an output folder is locked while a run
// writes into it, holds a manifest of what its run wrote (.sedrock-run.json), and is refused when
// it holds files that no sedrock run's manifest lists. A new run into a finished run's folder
// replaces the earlier run's files as it writes its own and, once it has written its summary,
// removes the earlier files it did not write again (and says which). --resume keeps everything.
#pragma once
#include <string>

namespace sedrock::app {

/// The manifest and lock file names (inside each output folder).
constexpr const char* kManifestName = ".sedrock-run.json";
constexpr const char* kLockName = ".sedrock-lock";

/// The name the manifest records as the folder's writer (run_app sets it).
void set_output_app_name(const std::string& name);

/// @brief Take `dir` for this run: create it (and its parents), prove it writable, lock it
/// (flock on dir/.sedrock-lock, released when the process ends, however it ends) and check what it
/// holds. Without `resume` the folder must be empty, or the folder of an earlier run of the same
/// app: everything in it listed by its manifest, or the manifest of a run that did not finish
/// (whose files are all its own, the folder having been locked). Throws dem::InputError naming '--out' otherwise, or when another
/// process holds the lock. A folder this process already took is left as it is.
void take_output_folder(const std::string& dir, bool resume);

/// @brief What take_output_folder would refuse about the path alone, found without creating
/// anything (for --dry-run): `dir` must be a folder or creatable, its first existing ancestor a
/// writable folder. Throws dem::InputError naming '--out'.
void check_output_path(const std::string& dir);

/// @brief The run in `dir` is complete (its summary is written): without resume, remove the
/// earlier run's files that this run did not write again, and write the manifest of what the folder
/// now holds. Called by write_summary; again at exit for files written after the summary.
void finish_output_folder(const std::string& dir);

/// @brief Finish every folder whose run completed and release every folder this process took (its
/// lock closed, its state forgotten), so that a later run in the same process takes it afresh.
/// For callers that run several stages in one process (the Python module, after each run); an
/// app's folders are released when it exits.
void release_output_folders();

}  // namespace sedrock::app
