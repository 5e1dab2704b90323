// The action script of `liftplan gui --script FILE`: UI actions fed to the window frame by frame,
// for tests and demonstrations. One action a line; `#` starts a comment.
//
//   frames N              run N frames with no action
//   slider NAME VALUE     set controller NAME's slider to VALUE (units as in a scene: 30 deg,
//                         12.5 m), as dragging it there does; for a tugger line NAME, its
//                         tension (50 kN)
//   click LABEL           move the mouse to the centre of the button, step or tab LABEL as the
//                         last frame drew it, press the left button for one frame, release it
//   mouse X Y             move the mouse to window pixel (X, Y)
//   down, up              press or release the left mouse button
//   drag DX DY            with the left button down, move the mouse by (DX, DY) over 10 frames
//   wheel D               turn the mouse wheel by D notches
//   name TEXT             type TEXT into the new step's name field
//   preset P              isometric, side, plan or follow (the camera presets)
//   capture FILE          write the window's framebuffer as PNG
//   snapshot FILE         the snapshot button, writing FILE
//   save FILE             the save button, writing FILE
//   dump FILE             write the window's state as JSON: the view's place in the window and
//                         its camera, every hook and load position, the checks as the table
//                         shows them, the diagnosis, the plan's steps
//   quit                  close the window
//   play time             play the plan in time with simulate's engine, from t = 0 (the
//                         frames that follow advance it by their time at the speed factor)
//   pause                 pause the time play
//   advance T             run the time play (started, paused, when it is not running) by T of
//                         simulated time (2.5 s), in whole time steps, then draw a frame
//   speed F               the time play's speed factor, 0.1 to 100 times real time
//   restart               the time play from t = 0 again
//
// A script that ends without `quit` leaves the window open for the engineer.
#pragma once

#include <string>
#include <vector>

namespace liftplan {

struct ScriptAction {
  std::string verb;
  std::vector<std::string> args;  // `slider`: name, value; `name`: the rest of the line
  int line = 0;
};

// Reads FILE. On an unknown verb or wrong arguments returns false and
// "FILE:LINE:COL: error: expected ..., found ..." in `error`.
bool ReadScript(const std::string& path, std::vector<ScriptAction>& actions, std::string& error);

}  // namespace liftplan
