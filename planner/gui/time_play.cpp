// The window's time play (window.h): the plan run by `simulate`'s engine (GuiSession's time
// play), its controls under the plan, the engine advanced frame by frame, its plots.
#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "planner/gui/window.h"

namespace liftplan {
namespace {

const ImVec4 kBehind(1.0f, 0.55f, 0.30f, 1.0f);
// A frame runs the engine for this long at most, so that the window keeps answering.
constexpr double kEngineBudgetSec = 0.030;
// "+1 frame" advances by a frame's worth at the speed factor: a frame of 60 per second.
constexpr double kNominalFrameSec = 1.0 / 60.0;

float PlotValue(void* data, int i) {
  const auto* p = static_cast<const std::pair<const TimePlot*, int>*>(data);
  return p->first->value(static_cast<size_t>(i), static_cast<size_t>(p->second));
}

}  // namespace

bool GuiWindow::StartTimePlay() {
  std::string error;
  time_owed_ = 0.0;
  time_behind_ = false;
  playing_ = false;
  if (!session_.StartTimePlay(error)) {
    StatusLine(error, true);
    time_playing_ = false;
    return false;
  }
  view_dirty_ = true;
  return true;
}

void GuiWindow::TimeControls() {
  ImGui::Separator();
  if (!session_.time_play()) {
    if (ImGui::Button("Play in time")) {
      if (StartTimePlay()) time_playing_ = true;
    }
    Remember("Play in time");
    ImGui::SameLine();
    ImGui::TextDisabled("the plan with simulate's engine");
    return;
  }
  const SimulatePlayer& p = *session_.player();
  const int n = static_cast<int>(session_.model().plan.size());
  ImGui::Text("In time: t = %.3f s, step %d/%d %s (%s)", p.time_sec(), p.step_index() + 1, n,
              session_.result().name.c_str(), PhaseName(p.phase()));
  const char* play = time_playing_ ? "Pause in time" : "Resume in time";
  if (ImGui::Button(play) && !p.finished()) time_playing_ = !time_playing_;
  Remember(play);
  ImGui::SameLine();
  const auto step = [&](int64_t steps) {
    time_playing_ = false;
    session_.AdvanceTime(std::max<int64_t>(1, steps));
    view_dirty_ = true;
  };
  if (ImGui::Button("+dt")) step(1);
  Remember("+dt");
  ImGui::SameLine();
  if (ImGui::Button("+frame")) {
    step(static_cast<int64_t>(std::llround(time_speed_ * kNominalFrameSec / p.dt_sec())));
  }
  Remember("+frame");
  ImGui::SameLine();
  if (ImGui::Button("Restart")) {
    const bool was = time_playing_;
    if (StartTimePlay()) time_playing_ = was;
  }
  Remember("Restart");
  ImGui::SameLine();
  if (ImGui::Button("Statics")) {
    time_playing_ = false;
    session_.StopTimePlay();
    view_dirty_ = true;
  }
  Remember("Statics");
  ImGui::SetNextItemWidth(200.0f);
  ImGui::SliderFloat("speed x real time", &time_speed_, 0.1f, 100.0f, "%.1f",
                     ImGuiSliderFlags_Logarithmic);
  Remember("time speed");
  if (time_behind_) {
    ImGui::TextColored(kBehind, "cannot keep up: %.1f x real time reached", time_reached_);
  }
  if (p.finished()) {
    ImGui::TextWrapped("%s", p.code() == 0 ? "The plan has run to its end; every check passed."
                             : p.code() == 1
                                 ? "The plan has run to its end; checks failed (see the status)."
                                 : "The engine stopped (see the status).");
  }
}

void GuiWindow::AdvanceTimePlay(double dt) {
  if (!session_.time_play() || !time_playing_) return;
  const SimulatePlayer& p = *session_.player();
  if (p.finished()) {
    time_playing_ = false;
    return;
  }
  // The clock runs at the speed factor; the engine runs the whole time steps it is behind,
  // for kEngineBudgetSec at most.
  time_owed_ += dt * time_speed_;
  const int64_t want = static_cast<int64_t>(std::floor(time_owed_ / p.dt_sec()));
  const auto t0 = std::chrono::steady_clock::now();
  int64_t ran = 0;
  while (ran < want) {
    const int64_t chunk = std::min<int64_t>(want - ran, 20);
    const int64_t k = session_.AdvanceTime(chunk);
    ran += k;
    if (k < chunk) break;
    const double spent =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (spent > kEngineBudgetSec) break;
  }
  time_owed_ -= static_cast<double>(ran) * p.dt_sec();
  time_behind_ = ran < want && !p.finished();
  if (time_behind_) {
    // What could not be run is dropped: the play goes on from here, slower than asked.
    time_reached_ = dt > 0.0 ? static_cast<double>(ran) * p.dt_sec() / dt : 0.0;
    time_owed_ = 0.0;
  }
  if (p.finished()) {
    time_playing_ = false;
    const std::string& why = session_.diagnosis();
    StatusLine(why.empty() ? "the plan has run to its end in time" : why, !why.empty());
  }
  if (ran > 0) view_dirty_ = true;
}

// One series of the time play's plot, over the simulated time it holds.
void GuiWindow::TimePlotLine(int series) {
  const TimePlot& plot = session_.time_plot();
  if (plot.size() < 2) return;
  std::pair<const TimePlot*, int> data(&plot, series);
  char overlay[64];
  std::snprintf(overlay, sizeof overlay, "%.1f to %.1f s", plot.time(0),
                plot.time(plot.size() - 1));
  ImGui::PushID(series);
  ImGui::PlotLines("##time", PlotValue, &data, static_cast<int>(plot.size()), 0, overlay, FLT_MAX,
                   FLT_MAX, ImVec2(ImGui::GetContentRegionAvail().x, 32.0f));
  ImGui::PopID();
}

}  // namespace liftplan
