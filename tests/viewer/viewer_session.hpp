#pragma once

// The viewer driven as a person drives it: `relief view` in a real window on a private X server (Xvfb),
// mouse and keys sent by xdotool, the viewer's per-frame trace (RELIEF_VIEWER_TRACE) and its status
// lines read back from its log. A test writes the actions as shell lines; helpers available there:
//   frames N        wait until the viewer has drawn N more frames (input is read once a frame)
//   view X Y        move the mouse to (X, Y) in window pixels
//   shot NAME       F12, then wait for the screenshot and rename it NAME (the 3D view alone)
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace relief::test {

struct ViewerRun {
  int status = -1;
  std::string log;

  // The trace lines ("trace: frame N ms ... eye X Y Z yaw ... "), parsed into key -> numbers.
  struct Frame {
    int index = 0;
    double ms = 0.0;
    double eye[3] = {0, 0, 0};
    double yaw = 0.0, pitch = 0.0, above = 0.0, speed = 0.0;
    bool flying = false, panel = false, dirty = false, generating = false;
    int view_width = 0, view_height = 0;
    std::size_t undo = 0;
    unsigned seed = 0;
  };
  std::vector<Frame> frames() const {
    std::vector<Frame> out;
    std::istringstream lines(log);
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("trace: frame ", 0) != 0) continue;
      std::istringstream in(line.substr(7));
      Frame f;
      std::string key;
      int flag = 0;
      while (in >> key) {
        if (key == "frame")
          in >> f.index;
        else if (key == "ms")
          in >> f.ms;
        else if (key == "eye")
          in >> f.eye[0] >> f.eye[1] >> f.eye[2];
        else if (key == "yaw")
          in >> f.yaw;
        else if (key == "pitch")
          in >> f.pitch;
        else if (key == "above")
          in >> f.above;
        else if (key == "flying")
          in >> flag, f.flying = flag != 0;
        else if (key == "speed")
          in >> f.speed;
        else if (key == "panel")
          in >> flag, f.panel = flag != 0;
        else if (key == "view")
          in >> f.view_width >> f.view_height;
        else if (key == "dirty")
          in >> flag, f.dirty = flag != 0;
        else if (key == "undo")
          in >> f.undo;
        else if (key == "generating")
          in >> flag, f.generating = flag != 0;
        else if (key == "seed")
          in >> f.seed;
      }
      out.push_back(f);
    }
    return out;
  }
  bool says(const std::string& text) const { return log.find(text) != std::string::npos; }
};

// Runs `relief view ARGS` in `folder` (its working folder: screenshots land there) with a window of
// 1280 x 720 on a 1400 x 900 screen, waits for its first frames, runs `actions`, then ends it (SIGTERM;
// a viewer that died earlier shows in the status and the log).
inline ViewerRun run_viewer_session(const std::filesystem::path& folder, const std::string& args,
                                    const std::string& actions, const std::string& environment = "") {
  const std::filesystem::path script = folder / "session.sh";
  std::ofstream(script)
      << "set -u\ncd '" << folder.string() << "'\n"
      << "export RELIEF_VIEWER_TRACE=1 " << environment << "\n"
      << RELIEF_BINARY << " view --samples 1 --width 1280 --height 720 " << args << " > viewer.log 2>&1 &\n"
      << "pid=$!\n"
      << "count() { local n; n=$(grep -c '^trace: frame' viewer.log 2>/dev/null); echo ${n:-0}; }\n"
      << "frames() { local goal=$(( $(count) + $1 )); local tries=0;\n"
      << "  while [ $(count) -lt $goal ]; do sleep 0.05; tries=$((tries + 1));\n"
      << "    if [ $tries -gt 2400 ] || ! kill -0 $pid 2>/dev/null; then\n"
      << "      echo \"frames $1: the viewer stopped drawing\"; exit 3; fi; done; }\n"
      << "frames 3\n"
      << "W=$(xdotool search --sync --name '^Relief$' | head -1)\n"
      << "xdotool windowmove $W 0 0; xdotool windowfocus $W 2>/dev/null; frames 2\n"
      << "view() { xdotool mousemove --window $W $1 $2; }\n"
      << "shot() { local before=$(ls relief-*.png 2>/dev/null | wc -l); xdotool key F12;\n"
      << "  local tries=0; while [ $(ls relief-*.png 2>/dev/null | wc -l) -le $before ]; do\n"
      << "    sleep 0.05; tries=$((tries + 1)); [ $tries -gt 1200 ] && return 1; done;\n"
      << "  sleep 0.2; mv \"$(ls -t relief-*.png | head -1)\" \"$1\"; }\n"
      << actions << "\n"
      << "frames 2\n"
      << "kill -0 $pid || { wait $pid; exit 4; }\n"
      << "kill $pid; wait $pid; exit 0\n";
  const std::string command = "xvfb-run -a -s '-screen 0 1400x900x24' bash " + script.string() + " > " +
                              (folder / "session.log").string() + " 2>&1";
  ViewerRun run;
  run.status = std::system(command.c_str());
  std::ifstream log_file(folder / "viewer.log");
  run.log.assign(std::istreambuf_iterator<char>(log_file), std::istreambuf_iterator<char>());
  std::ifstream session_file(folder / "session.log");
  const std::string session((std::istreambuf_iterator<char>(session_file)), std::istreambuf_iterator<char>());
  if (run.status != 0) run.log += "\n--- session ---\n" + session;
  return run;
}

}  // namespace relief::test
