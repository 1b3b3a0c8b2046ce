// Test helpers that run vedo-sim as a child process (fork/exec, so that a
// test can signal it), capture its stdout, stderr and exit status, and keep
// scratch files in a private temporary folder.
#pragma once

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include <hdf5.h>

namespace vedo::test {

// A fresh folder under the system temp dir, removed with everything in it.
class TempDir {
public:
  explicit TempDir(const std::string& tag = "vedo-test") {
    std::string tmpl = (std::filesystem::temp_directory_path() / (tag + "-XXXXXX")).string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed for " + tmpl);
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(file(name)) << text;
    return file(name);
  }

private:
  std::filesystem::path path_;
};

struct ProcResult {
  int code = -1;  // exit status if the child exited
  int signal = 0; // the terminating signal if it did not (a crash)
  std::string out, err;
  std::string all() const { return out + err; }
};

inline std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// Runs argv in cwd. With interruptAfter > 0, sends SIGINT (as Ctrl-C would)
// that many seconds after `startedWhen` exists (at once if empty; at most 60 s
// of waiting, so that a loaded machine does not signal before the child has
// set up), then waits for the child to finish.
inline ProcResult runProcess(const std::vector<std::string>& argv, const std::string& cwd,
                             double interruptAfter = 0, const std::string& startedWhen = "") {
  const std::string outFile = cwd + "/.stdout", errFile = cwd + "/.stderr";
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    // Only async-signal-safe calls from here to exec.
    if (chdir(cwd.c_str()) != 0) _exit(126);
    const int o = open(outFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open(errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (o < 0 || e < 0) _exit(126);
    dup2(o, 1);
    dup2(e, 2);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  if (interruptAfter > 0) {
    for (int k = 0; k < 1200 && !startedWhen.empty() && !std::filesystem::exists(startedWhen); ++k)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::this_thread::sleep_for(std::chrono::duration<double>(interruptAfter));
    kill(pid, SIGINT);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error("waitpid failed");
  ProcResult r;
  if (WIFEXITED(status)) r.code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.out = slurp(outFile);
  r.err = slurp(errFile);
  return r;
}

inline ProcResult vedoSim(const std::vector<std::string>& args, const std::string& cwd,
                          double interruptAfter = 0, const std::string& startedWhen = "") {
  std::vector<std::string> argv{VEDO_SIM};
  argv.insert(argv.end(), args.begin(), args.end());
  return runProcess(argv, cwd, interruptAfter, startedWhen);
}

// Frames in a result file (extent of /frames/position along time), or -1 if
// the file cannot be opened or lacks the dataset: "readable" means HDF5
// opens it and the frames written so far are there.
inline long long resultFrames(const std::string& path) {
  H5E_auto2_t oldFn = nullptr;
  void* oldData = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &oldFn, &oldData);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); // a missing file is an answer, not noise
  long long frames = -1;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f >= 0) {
    const hid_t d = H5Dopen2(f, "/frames/position", H5P_DEFAULT);
    if (d >= 0) {
      const hid_t s = H5Dget_space(d);
      hsize_t dims[3] = {0, 0, 0};
      if (H5Sget_simple_extent_ndims(s) == 3 && H5Sget_simple_extent_dims(s, dims, nullptr) == 3) {
        // Read the last frame too: extent alone does not prove the data is there.
        std::vector<double> buf(dims[1] * 3);
        bool ok = true;
        if (dims[0] > 0) {
          const hsize_t start[3] = {dims[0] - 1, 0, 0}, count[3] = {1, dims[1], 3};
          H5Sselect_hyperslab(s, H5S_SELECT_SET, start, nullptr, count, nullptr);
          const hid_t m = H5Screate_simple(3, count, nullptr);
          ok = H5Dread(d, H5T_NATIVE_DOUBLE, m, s, H5P_DEFAULT, buf.data()) >= 0;
          H5Sclose(m);
        }
        if (ok) frames = (long long)dims[0];
      }
      H5Sclose(s);
      H5Dclose(d);
    }
    H5Fclose(f);
  }
  H5Eset_auto2(H5E_DEFAULT, oldFn, oldData);
  return frames;
}

inline bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The small scenario the command-line tests run (one bead over a floor):
// `endTime` in seconds as written, `output` the output map, `plugins` the
// list's body. Tests that locate errors edit tokens of it: keep its lines.
inline std::string beadOverFloor(const std::string& endTime = "2.0e-4",
                                 const std::string& output = "{file: out.h5, every: 1.0e-4}",
                                 const std::string& plugins = "spheres, walls, contact-laws") {
  return "vedo: 1\nplugins: [" + plugins + "]\nsystem:\n  dt: 1.0e-5\n  end_time: " + endTime +
         "\n  output: " + output + R"(
models:
  bead: {shape: sphere, radius: 1.0e-3, density: 2500, behavior: mobile, group: beads}
  floor: {shape: plane, behavior: fixed, group: walls, density: 0}
objects:
  - {model: bead, position: [0, 0, 0.002]}
  - {model: floor, position: [0, 0, 0]}
interactions:
  - between: [beads, walls]
    solver: hertz-mindlin
    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}
)";
}

} // namespace vedo::test
