// `liftplan gui SCENE`: the interactive window (window.h), as the command line calls it.
#pragma once

#include <string>
#include <vector>

#include "engine/compile/document.h"
#include "planner/base/outcome.h"

namespace liftplan {

struct GuiWindowOptions {
  int width = 1280;  // px, the window
  int height = 800;
  std::string script;  // an action script (script.h); empty: none
  // The view's size while the engineer interacts (a slider held, the camera dragged, a play
  // running), as a fraction of the view panel's size in each direction; the view is drawn
  // again at full size at the first frame without interaction. 1: always full size.
  double live_view_scale = 0.5;
};

// Opens the scene in the window and runs it until it is closed or its script quits. Exit 2
// (through `outcome`, with the message) with how to run it when there is no display, on a scene
// that does not compile or a bad script.
void RunGui(const std::string& scene, const std::vector<Override>& overrides,
            const GuiWindowOptions& options, Outcome& outcome);

}  // namespace liftplan
