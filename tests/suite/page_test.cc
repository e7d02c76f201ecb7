// The review page in a real browser: `autopath suite run` on a passing and a failing case with
// --video failed, then headless Chromium (Debian's `chromium`) loads DIR/index.html from the file
// system. Driven through the DevTools protocol over a pipe (--remote-debugging-pipe: JSON messages
// ended by NUL on file descriptors 3 and 4), so no server, port or extra library is needed. Checks: one
// table row per case, sorting and filtering work, the failed case's video plays (readyState, duration
// equal to the run's simulated time within two frames) and the page raises no console error, no
// uncaught exception and no failed load.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "suite_files.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::string kBinary = AUTOPATH_BINARY;
const std::string kData = std::string(AUTOPATH_SOURCE_DIR) + "/tests/suite/data/";

// Headless Chromium with the DevTools protocol on a pipe.
class Browser {
 public:
  explicit Browser(const fs::path& profile) {
    int to[2], from[2];
    if (pipe(to) != 0 || pipe(from) != 0) throw std::runtime_error("pipe");
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("fork");
    if (pid_ == 0) {
      // fds 3 and 4 are where Chromium reads commands and writes replies.
      const int in = dup(to[0]), out = dup(from[1]);
      dup2(in, 3);
      dup2(out, 4);
      const int log = open((profile / "chromium.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(log, 1);
      dup2(log, 2);
      const std::string dir = "--user-data-dir=" + profile.string();
      execlp("chromium", "chromium", "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--mute-audio",
             "--remote-debugging-pipe", "--autoplay-policy=no-user-gesture-required", dir.c_str(),
             static_cast<char*>(nullptr));
      _exit(127);
    }
    close(to[0]);
    close(from[1]);
    write_ = to[1];
    read_ = from[0];
  }
  ~Browser() {
    close(write_);
    close(read_);
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }

  // Sends a command and returns its result; events that arrive meanwhile are kept in events().
  nlohmann::json Call(const std::string& method, const nlohmann::json& params, const std::string& session = "",
                      double timeout_s = 30.0) {
    nlohmann::json m = {{"id", ++id_}, {"method", method}, {"params", params}};
    if (!session.empty()) m["sessionId"] = session;
    const std::string text = m.dump() + '\0';
    if (write(write_, text.data(), text.size()) != static_cast<ssize_t>(text.size())) throw std::runtime_error("write");
    const auto deadline = Clock::now() + std::chrono::milliseconds(static_cast<long>(timeout_s * 1000));
    for (;;) {
      const nlohmann::json r = Next(deadline, method);
      if (r.contains("id") && r["id"] == id_) {
        if (r.contains("error")) throw std::runtime_error(method + ": " + r["error"].dump());
        return r["result"];
      }
      events_.push_back(r);
    }
  }
  // Waits for an event named `method`.
  nlohmann::json WaitFor(const std::string& method, double timeout_s) {
    for (const nlohmann::json& e : events_) {
      if (e.value("method", "") == method) return e;
    }
    const auto deadline = Clock::now() + std::chrono::milliseconds(static_cast<long>(timeout_s * 1000));
    for (;;) {
      nlohmann::json e = Next(deadline, method);
      events_.push_back(e);
      if (e.value("method", "") == method) return e;
    }
  }
  const std::vector<nlohmann::json>& events() const { return events_; }

 private:
  nlohmann::json Next(Clock::time_point deadline, const std::string& waiting_for) {
    for (;;) {
      const std::size_t end = buffer_.find('\0');
      if (end != std::string::npos) {
        const std::string message = buffer_.substr(0, end);
        buffer_.erase(0, end + 1);
        return nlohmann::json::parse(message);
      }
      const int left_ms = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count());
      if (left_ms <= 0) throw std::runtime_error("Chromium: no answer in time to " + waiting_for);
      pollfd p{read_, POLLIN, 0};
      if (poll(&p, 1, left_ms) <= 0) continue;
      char chunk[65536];
      const ssize_t n = read(read_, chunk, sizeof(chunk));
      if (n <= 0) throw std::runtime_error("Chromium closed the pipe (see chromium.log)");
      buffer_.append(chunk, static_cast<std::size_t>(n));
    }
  }

  pid_t pid_ = -1;
  int write_ = -1, read_ = -1;
  int id_ = 0;
  std::string buffer_;
  std::vector<nlohmann::json> events_;
};

// The page's own checks, run in it: rows, sorting, filtering, and a video played for a while.
const char* kChecks = R"((async () => {
  const out = {};
  const rows = () => Array.from(document.querySelectorAll('#cases tbody tr'));
  out.rows = rows().length;
  out.sections = document.querySelectorAll('section.case').length;
  const heads = document.querySelectorAll('#cases thead th');
  const col = Array.from(heads).findIndex(h => h.textContent.startsWith('sim time'));
  heads[col].click();
  const up = rows().map(r => parseFloat(r.cells[col].dataset.value));
  heads[col].click();
  const down = rows().map(r => parseFloat(r.cells[col].dataset.value));
  out.sorts = up.every((v, i) => i === 0 || up[i - 1] <= v) && down.every((v, i) => i === 0 || down[i - 1] >= v) &&
              up[0] !== down[0];
  const filter = document.getElementById('filter');
  filter.value = 'fail';
  filter.dispatchEvent(new Event('change'));
  out.failRowsShown = rows().filter(r => !r.hidden).length;
  filter.value = 'all';
  filter.dispatchEvent(new Event('change'));
  const v = document.querySelector('video.run');
  out.videos = document.querySelectorAll('video.run').length;
  if (!v) return out;
  if (v.readyState < 1) {
    await new Promise((ok, fail) => {
      v.addEventListener('loadedmetadata', ok, {once: true});
      v.addEventListener('error', () => fail(new Error('video error ' + (v.error && v.error.code))), {once: true});
    });
  }
  await v.play();
  await new Promise(ok => { const t = () => v.currentTime > 0.5 ? ok() : setTimeout(t, 50); t(); });
  out.readyState = v.readyState;
  out.duration = v.duration;
  out.currentTime = v.currentTime;
  out.paused = v.paused;
  out.simTime = parseFloat(v.dataset.simTime);
  return out;
})())";

TEST(ReviewPageInChromium, OneRowPerCaseAVideoThatPlaysAndNoConsoleError) {
  const fs::path d = autopath::testing::TempDir("page");
  fs::create_directories(d / "profile");
  const fs::path out = d / "out";
  ASSERT_EQ(autopath::testing::Shell(kBinary + " suite run " + kData + "page.yaml --jobs 2 --video failed --out " +
                                         out.string(), d / "log"), 1)
      << "one case fails by design: " << autopath::testing::Slurp(d / "log");
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  ASSERT_EQ(summary["total"], 2);
  ASSERT_EQ(summary["cases"][1]["video"], "video.mp4") << "the failed case was run again for its video";
  ASSERT_TRUE(fs::is_regular_file(out / "index.html"));

  Browser browser(d / "profile");
  const std::string target = browser.Call("Target.createTarget", {{"url", "about:blank"}})["targetId"];
  const std::string session = browser.Call("Target.attachToTarget", {{"targetId", target}, {"flatten", true}})["sessionId"];
  browser.Call("Runtime.enable", nlohmann::json::object(), session);
  browser.Call("Log.enable", nlohmann::json::object(), session);
  browser.Call("Page.enable", nlohmann::json::object(), session);
  browser.Call("Page.navigate", {{"url", "file://" + fs::absolute(out / "index.html").string()}}, session);
  browser.WaitFor("Page.loadEventFired", 30.0);
  const nlohmann::json r = browser.Call("Runtime.evaluate",
                                        {{"expression", kChecks}, {"awaitPromise", true}, {"returnByValue", true}},
                                        session, 60.0);
  ASSERT_FALSE(r.contains("exceptionDetails")) << r.dump(2);
  const nlohmann::json v = r["result"]["value"];
  EXPECT_EQ(v["rows"], 2) << v.dump();
  EXPECT_EQ(v["sections"], 2);
  EXPECT_TRUE(v["sorts"].get<bool>()) << v.dump();
  EXPECT_EQ(v["failRowsShown"], 1);
  ASSERT_EQ(v["videos"], 1);
  EXPECT_GE(v["readyState"].get<int>(), 2) << "HAVE_CURRENT_DATA or better while playing";
  EXPECT_FALSE(v["paused"].get<bool>());
  EXPECT_GT(v["currentTime"].get<double>(), 0.5);
  const double sim = summary["cases"][1]["metrics"]["sim_time_s"].get<double>();
  EXPECT_EQ(v["simTime"].get<double>(), sim);
  EXPECT_NEAR(v["duration"].get<double>(), sim, 2.0 / 30.0) << "the video's clock is the simulation's, 30 frames/s";

  for (const nlohmann::json& e : browser.events()) {
    const std::string m = e.value("method", "");
    EXPECT_NE(m, "Runtime.exceptionThrown") << e.dump();
    if (m == "Runtime.consoleAPICalled") {
      EXPECT_NE(e["params"]["type"], "error") << e.dump();
      EXPECT_NE(e["params"]["type"], "assert") << e.dump();
    }
    if (m == "Log.entryAdded") {
      EXPECT_NE(e["params"]["entry"]["level"], "error") << e.dump();
    }
  }
  fs::remove_all(d);
}

}  // namespace
