// The hostile-input corpus: every case in tests/hostile/cases/*.cases is one ctest test. A case gives
// pdw the files it is handed, runs one command line (as an argument vector, never through a shell),
// and checks the exit code, the whole one-line message of a refusal (a substring of the output when
// it succeeds), that every file that existed before the command is byte-identical afterwards, and
// that no injected command ran (no file named PWNED appears anywhere in its folder).
// tests/hostile/README.md describes the format.

#include <fcntl.h>
#include <grp.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "reports/synthetic_run.hpp"

namespace pdw::hostile {
namespace {

namespace fs = std::filesystem;

/// One line of a case: its directive and its arguments, escapes already decoded.
struct Directive {
  std::string name;
  std::vector<std::string> args;
  int line = 0;
};

struct Case {
  std::string name;   ///< [name] in the file; the test's name
  std::string file;   ///< which .cases file, for messages
  int line = 0;
  std::vector<Directive> given;   ///< set-up, in order
  std::vector<std::string> argv;  ///< the pdw command line, without "pdw"
  int exit_code = -1;
  std::string message;            ///< substring of stderr (of stdout when exit 0)
  std::vector<Directive> checks;  ///< absent / present / contains / lacks
  long long file_size_limit = -1; ///< `limit file_size N`: RLIMIT_FSIZE of pdw (bytes); -1: none
  int stderr_lines = 1;           ///< `lines N`: a failure after the command began (a banner first)
  bool unprivileged = false;      ///< `user unprivileged`: pdw runs as a user whom file modes bind
};

int HexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

/// Splits a line into words: blanks separate them; "..." holds blanks and C escapes (\n \r \t \\ \"
/// \xHH, the last for any byte, e.g. invalid UTF-8). Outside quotes a backslash is a plain byte.
std::vector<std::string> Words(const std::string& line, const std::string& where) {
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i < line.size()) {
    if (line[i] == ' ' || line[i] == '\t') {
      ++i;
      continue;
    }
    std::string w;
    if (line[i] == '"') {
      ++i;
      for (;;) {
        if (i >= line.size()) throw std::runtime_error(where + ": unterminated \"");
        const char c = line[i++];
        if (c == '"') break;
        if (c != '\\') {
          w += c;
          continue;
        }
        if (i >= line.size()) throw std::runtime_error(where + ": a lone \\ at the end");
        const char e = line[i++];
        if (e == 'n') w += '\n';
        else if (e == 'r') w += '\r';
        else if (e == 't') w += '\t';
        else if (e == '\\' || e == '"') w += e;
        else if (e == 'x' && i + 1 < line.size() && HexDigit(line[i]) >= 0 && HexDigit(line[i + 1]) >= 0) {
          w += static_cast<char>(HexDigit(line[i]) * 16 + HexDigit(line[i + 1]));
          i += 2;
        } else {
          throw std::runtime_error(where + ": unknown escape \\" + std::string(1, e));
        }
      }
    } else {
      while (i < line.size() && line[i] != ' ' && line[i] != '\t') w += line[i++];
    }
    words.push_back(w);
  }
  return words;
}

std::vector<Case> LoadCases() {
  std::vector<Case> cases;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(PDW_HOSTILE_CASES)) {
    if (e.path().extension() == ".cases") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) {
    std::ifstream in(f);
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      const std::string where = f.filename().string() + ":" + std::to_string(n);
      const std::size_t start = line.find_first_not_of(" \t");
      if (start == std::string::npos || line[start] == '#') continue;
      if (line[start] == '[') {
        const std::size_t end = line.find(']', start);
        if (end == std::string::npos) throw std::runtime_error(where + ": [name without ]");
        Case c;
        c.name = line.substr(start + 1, end - start - 1);
        c.file = f.filename().string();
        c.line = n;
        for (const char ch : c.name) {
          if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_') throw std::runtime_error(where + ": a case name is letters, digits and _");
        }
        for (const Case& other : cases) {
          if (other.name == c.name) throw std::runtime_error(where + ": case " + c.name + " is already defined");
        }
        cases.push_back(c);
        continue;
      }
      if (cases.empty()) throw std::runtime_error(where + ": a directive before the first [case]");
      Case& c = cases.back();
      std::vector<std::string> w = Words(line, where);
      Directive d{w[0], {w.begin() + 1, w.end()}, n};
      if (d.name == "given") {
        if (d.args.empty()) throw std::runtime_error(where + ": given what?");
        c.given.push_back({d.args[0], {d.args.begin() + 1, d.args.end()}, n});
      } else if (d.name == "pdw") {
        c.argv = d.args;
      } else if (d.name == "exit") {
        if (d.args.size() != 1) throw std::runtime_error(where + ": exit N");
        c.exit_code = std::stoi(d.args[0]);
      } else if (d.name == "lines") {
        if (d.args.size() != 1) throw std::runtime_error(where + ": lines N");
        c.stderr_lines = std::stoi(d.args[0]);
      } else if (d.name == "limit") {
        if (d.args.size() != 2 || d.args[0] != "file_size") throw std::runtime_error(where + ": limit file_size BYTES");
        c.file_size_limit = std::stoll(d.args[1]);
      } else if (d.name == "user") {
        if (d.args.size() != 1 || d.args[0] != "unprivileged") throw std::runtime_error(where + ": user unprivileged");
        c.unprivileged = true;
      } else if (d.name == "message") {
        if (d.args.size() != 1) throw std::runtime_error(where + ": message \"TEXT\"");
        c.message = d.args[0];
      } else if (d.name == "absent" || d.name == "present" || d.name == "contains" || d.name == "lacks" ||
                 d.name == "only_new") {
        c.checks.push_back(d);
      } else {
        throw std::runtime_error(where + ": unknown directive '" + d.name + "'");
      }
    }
  }
  for (const Case& c : cases) {
    if (c.argv.empty() || c.exit_code < 0) {
      throw std::runtime_error(c.file + ":" + std::to_string(c.line) + ": case " + c.name + " needs a pdw line and an exit line");
    }
    if (c.exit_code != 0 && c.message.empty()) {
      throw std::runtime_error(c.file + ":" + std::to_string(c.line) + ": case " + c.name + " refuses: give its whole message line");
    }
  }
  return cases;
}

const std::vector<Case>& AllCases() {
  static const std::vector<Case> cases = LoadCases();
  return cases;
}

/// {dir} is the case's own folder (absolute), {src} the source tree.
std::string Expand(std::string s, const fs::path& dir) {
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"{dir}", dir.string()}, {"{src}", PDW_SOURCE_DIR}}) {
    for (std::size_t p = s.find(key); p != std::string::npos; p = s.find(key, p + value.size())) s.replace(p, key.size(), value);
  }
  return s;
}

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Outcome {
  int code = -1;  ///< exit code, 128 + N for a signal, -1 when it could not be started or timed out
  std::string out, err;
};

/// The pdw the corpus runs. NOTE: PDW_HOSTILE_PDW runs it against another pdw (an older build, to
/// see that a case fails where the defect is); the default is the pdw built beside this test.
std::string PdwBinary() {
  const char* other = std::getenv("PDW_HOSTILE_PDW");
  return other && *other ? other : PDW_BINARY;
}

/// How pdw is started: a file size limit, and for `user unprivileged` another user, with the binary
/// and the environment that user can reach.
struct RunAs {
  long long file_size_limit = -1;     ///< RLIMIT_FSIZE in bytes; -1: none
  int uid = -1, gid = -1;             ///< the user and group to become; -1: stay who we are
  fs::path binary;                    ///< the pdw to start; empty: PdwBinary()
  std::vector<std::string> environment;  ///< with uid >= 0: the whole environment pdw gets
};

/// For `user unprivileged` when the test runs as root (as in CI containers), where file modes bind
/// nobody: pdw runs as the user `nobody` (65534), owner of the case's folder, so a mode of 0555 or
/// 0000 refuses it as it refuses any user. The source and build trees may lie where that user cannot
/// go (/root is 0700), so the binary and the sanitizers' suppression files it needs are copied into
/// the corpus's own folder, which it can reach. As another user, the modes bind already: nothing to do.
RunAs Unprivileged(const fs::path& dir, const fs::path& root, long long file_size_limit) {
  RunAs as;
  as.file_size_limit = file_size_limit;
  if (geteuid() != 0) return as;
  as.uid = as.gid = 65534;
  fs::permissions(root, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                            fs::perms::others_read | fs::perms::others_exec);
  as.binary = root / "pdw-unprivileged";
  if (!fs::exists(as.binary)) fs::copy_file(PdwBinary(), as.binary);
  fs::permissions(as.binary, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                 fs::perms::others_read | fs::perms::others_exec);
  for (char** e = environ; *e != nullptr; ++e) {
    std::string entry = *e;
    // ASAN_OPTIONS=...:suppressions=/path/file:... -> a copy of the file in `root`.
    const std::size_t at = entry.find("suppressions=");
    if (entry.find("SAN_OPTIONS=") != std::string::npos && at != std::string::npos) {
      const std::size_t from = at + std::string("suppressions=").size();
      const std::size_t to = std::min(entry.find(':', from), entry.size());
      const fs::path original = entry.substr(from, to - from);
      const fs::path copy = root / ("suppressions-" + original.filename().string());
      if (!fs::exists(copy)) fs::copy_file(original, copy);
      entry.replace(from, to - from, copy.string());
    }
    as.environment.push_back(entry);
  }
  // The case's folder and everything in it belong to that user; the modes the case gave stay.
  if (lchown(dir.c_str(), 65534, 65534) != 0) throw std::runtime_error("cannot hand the case's folder to nobody");
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
    if (lchown(it->path().c_str(), 65534, 65534) != 0) throw std::runtime_error("cannot hand " + it->path().string() + " to nobody");
  }
  return as;
}

/// Runs pdw with `args` in `cwd` (execv: no shell ever sees the words), stdin from /dev/null. With a
/// `file_size_limit` (bytes), no file pdw writes may grow beyond it: a write past it fails with EFBIG
/// as on a full disk (SIGXFSZ, which would kill pdw instead, is ignored).
Outcome RunPdw(const std::vector<std::string>& args, const fs::path& cwd, const fs::path& out_file, const fs::path& err_file,
               const RunAs& as = {}) {
  std::vector<std::string> argv{as.binary.empty() ? PdwBinary() : as.binary.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> c_argv;
  for (std::string& a : argv) c_argv.push_back(a.data());
  c_argv.push_back(nullptr);
  std::vector<std::string> env = as.environment;
  std::vector<char*> c_env;
  for (std::string& e : env) c_env.push_back(e.data());
  c_env.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return {};
  if (pid == 0) {
    const int in = open("/dev/null", O_RDONLY);
    const int out = open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0 || err < 0 || chdir(cwd.c_str()) != 0) _exit(126);
    dup2(in, 0);
    dup2(out, 1);
    dup2(err, 2);
    if (as.file_size_limit >= 0) {
      // NOTE: the limit holds for stdout and stderr too; a case's limit leaves room for the line.
      signal(SIGXFSZ, SIG_IGN);
      const rlimit limit{static_cast<rlim_t>(as.file_size_limit), static_cast<rlim_t>(as.file_size_limit)};
      if (setrlimit(RLIMIT_FSIZE, &limit) != 0) _exit(126);
    }
    if (as.uid >= 0) {
      // The group first: once the user is dropped, the group can no longer be changed.
      if (setgroups(0, nullptr) != 0 || setgid(static_cast<gid_t>(as.gid)) != 0 || setuid(static_cast<uid_t>(as.uid)) != 0) _exit(126);
    }
    if (as.uid >= 0) {
      execve(c_argv[0], c_argv.data(), c_env.data());
    } else {
      execv(c_argv[0], c_argv.data());
    }
    _exit(127);
  }
  // A case that hangs fails instead of holding up the suite (ctest's TIMEOUT is the outer bound).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(240);
  int status = 0;
  Outcome r;
  for (;;) {
    const pid_t w = waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      r.err = "(timed out)";
      return r;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
  r.out = ReadAll(out_file);
  r.err = ReadAll(err_file);
  return r;
}

/// Makes what a `given` line asks for, inside `dir`.
void Give(const Directive& g, const fs::path& dir, const fs::path& logs) {
  auto arg = [&](std::size_t i) {
    if (i >= g.args.size()) throw std::runtime_error("line " + std::to_string(g.line) + ": given " + g.name + " needs more arguments");
    return Expand(g.args[i], dir);
  };
  auto at = [&](std::size_t i) { return dir / arg(i); };
  if (g.name == "file") {
    fs::create_directories(at(0).parent_path());
    std::ofstream(at(0), std::ios::binary) << arg(1);
  } else if (g.name == "append") {
    std::ofstream(at(0), std::ios::binary | std::ios::app) << arg(1);
  } else if (g.name == "copy") {
    fs::create_directories(at(0).parent_path());
    fs::copy_file(fs::path(PDW_SOURCE_DIR) / arg(1), at(0));
  } else if (g.name == "mkdir") {
    fs::create_directories(at(0));
  } else if (g.name == "symlink") {
    fs::create_symlink(arg(1), at(0));
  } else if (g.name == "hardlink") {
    fs::create_hard_link(at(1), at(0));
  } else if (g.name == "mode") {
    // An octal mode, e.g. 0555 (a folder nobody may write into) or 0000 (a file nobody may read).
    fs::permissions(at(0), static_cast<fs::perms>(std::stoi(arg(1), nullptr, 8)));
  } else if (g.name == "run") {
    reports::SyntheticRunDef def;
    if (g.args.size() >= 3) {
      def.population = std::stoi(arg(1));
      def.generations = std::stoi(arg(2));
    }
    reports::WriteSyntheticRun(at(0).string(), def);
  } else if (g.name == "pdw") {
    std::vector<std::string> args;
    for (std::size_t i = 0; i < g.args.size(); ++i) args.push_back(arg(i));
    const Outcome r = RunPdw(args, dir, logs / "given.out", logs / "given.err");
    if (r.code != 0) throw std::runtime_error("line " + std::to_string(g.line) + ": given pdw failed (" + std::to_string(r.code) + "): " + r.err);
  } else {
    throw std::runtime_error("line " + std::to_string(g.line) + ": unknown given '" + g.name + "'");
  }
}

/// Every regular file under `dir` (symlinks followed for content), by path relative to `dir`. NOTE: a
/// folder a case made unreadable (`given mode`) is passed over when the suite does not run as root,
/// which alone can look inside it; as root (CI) every file is taken.
std::map<std::string, std::string> Snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied); it != fs::recursive_directory_iterator(); ++it) {
    std::error_code ec;
    if (fs::is_regular_file(it->path(), ec)) files[fs::relative(it->path(), dir).string()] = ReadAll(it->path());
  }
  return files;
}

/// Control bytes shown as escapes, so that a failure message about a hostile name stays readable.
std::string Show(const std::string& s) {
  std::string out;
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u >= 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
    } else {
      out += c;
    }
  }
  return out;
}

/// The case's name, not its bytes, in gtest's messages.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class Hostile : public ::testing::TestWithParam<Case> {};

TEST_P(Hostile, Case) {
  const Case& c = GetParam();
  SCOPED_TRACE(c.file + ":" + std::to_string(c.line) + ": [" + c.name + "]");
#if PDW_SANITIZE_THREAD
  // NOTE: GCC 12's ThreadSanitizer runtime dies of SIGBUS in its own MemoryAccessRange while
  // libLLVM's static constructors run, before main, when RLIMIT_FSIZE is as small as the corpus's
  // (4 kB: exit 66; with 1 MiB the same pdw runs and refuses as it should; the asan and plain
  // builds run with 4 kB): the limit defeats the sanitizer's runtime, not pdw.
  // These cases run in the default and asan builds (docs/sanitizers.md).
  if (c.file_size_limit >= 0) GTEST_SKIP() << "a file-size limit stops ThreadSanitizer's runtime at start-up";
#endif
  // NOTE: a fresh folder of its own for every case (mkdtemp), not one named after the process: a
  // failed case's folder is kept to look into, and a later process given the same pid must not
  // find it in its way (nor remove it).
  std::string root_name = (fs::temp_directory_path() / "pdw_hostile_XXXXXX").string();
  ASSERT_NE(mkdtemp(root_name.data()), nullptr) << "cannot make a folder in " << fs::temp_directory_path();
  const fs::path root = root_name;
  SCOPED_TRACE("the case's folder: " + root.string());
  const fs::path dir = root / c.name;
  const fs::path logs = root / (c.name + ".logs");
  fs::create_directories(dir);
  fs::create_directories(logs);
  for (const Directive& g : c.given) Give(g, dir, logs);
  const std::map<std::string, std::string> before = Snapshot(dir);

  std::vector<std::string> args;
  for (const std::string& a : c.argv) args.push_back(Expand(a, dir));
  RunAs as;
  as.file_size_limit = c.file_size_limit;
  if (c.unprivileged) as = Unprivileged(dir, root, c.file_size_limit);
  const Outcome r = RunPdw(args, dir, logs / "stdout", logs / "stderr", as);
  const std::string said = "stdout: " + Show(r.out) + "\nstderr: " + Show(r.err);

  EXPECT_EQ(r.code, c.exit_code) << said;
  if (c.exit_code != 0) {
    // A refusal is exactly one line on stderr, and the case gives that whole line: the file, the
    // line, the key and the valid range are each part of what is asserted, not only a fragment.
    // NOTE: `lines N` is for a failure after the command began, e.g. a disk that fills during a
    // render, whose banner line came first; the message is then the last line.
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), c.stderr_lines) << said;
    EXPECT_TRUE(!r.err.empty() && r.err.back() == '\n') << said;
    const std::size_t last = r.err.size() < 2 ? 0 : r.err.rfind('\n', r.err.size() - 2);
    const std::string last_line = last == 0 || last == std::string::npos ? r.err : r.err.substr(last + 1);
    EXPECT_EQ(Show(last_line), Show(Expand(c.message, dir) + "\n")) << said;
  } else if (!c.message.empty()) {
    const std::string where = r.out + r.err;
    EXPECT_NE(where.find(Expand(c.message, dir)), std::string::npos) << "expected '" << Show(c.message) << "'\n" << said;
  }
  // Nothing that was there before the command changed or went away.
  for (const auto& [path, content] : before) {
    std::error_code ec;
    if (!fs::is_regular_file(dir / path, ec)) {
      ADD_FAILURE() << "deleted: " << Show(path) << "\n" << said;
    } else if (ReadAll(dir / path) != content) {
      ADD_FAILURE() << "changed: " << Show(path) << "\n" << said;
    }
  }
  // An injected command in the corpus always creates a file named PWNED somewhere in {dir}.
  for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied); it != fs::recursive_directory_iterator(); ++it) {
    EXPECT_NE(it->path().filename().string(), "PWNED") << "a command ran: " << Show(it->path().string());
  }
  for (const Directive& d : c.checks) {
    const fs::path p = d.args.empty() ? dir : dir / Expand(d.args.at(0), dir);
    if (d.name == "absent") {
      EXPECT_FALSE(fs::exists(fs::symlink_status(p))) << "exists: " << Show(p.string()) << "\n" << said;
    } else if (d.name == "present") {
      EXPECT_TRUE(fs::exists(p)) << "missing: " << Show(p.string()) << "\n" << said;
    }
    if (d.name == "only_new") {
      // The command made no regular file but these (none at all with no arguments): a refusal or a
      // failure leaves no partial output and no temporary behind.
      std::set<std::string> allowed;
      for (const std::string& a : d.args) allowed.insert(fs::path(Expand(a, dir)).lexically_normal().string());
      for (const auto& [path, content] : Snapshot(dir)) {
        if (!before.count(path) && !allowed.count(path)) ADD_FAILURE() << "left behind: " << Show(path) << "\n" << said;
      }
      continue;
    }
    if (d.name == "contains" || d.name == "lacks") {
      const std::string text = ReadAll(p), want = Expand(d.args.at(1), dir);
      EXPECT_EQ(text.find(want) != std::string::npos, d.name == "contains")
          << Show(p.string()) << (d.name == "contains" ? " lacks " : " contains ") << "'" << Show(want) << "'";
    }
  }
  if (!HasFailure()) {
    // A case may have made a folder read-only (`given mode`): give it back to its owner first, or
    // a user other than root could not empty it.
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      if (it->is_directory(ec) && !it->is_symlink(ec)) fs::permissions(it->path(), fs::perms::owner_all, fs::perm_options::add, ec);
    }
    fs::remove_all(root);
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, Hostile, ::testing::ValuesIn(AllCases()),
                         [](const ::testing::TestParamInfo<Case>& param) { return param.param.name; });

}  // namespace
}  // namespace pdw::hostile
