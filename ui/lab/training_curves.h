// The curves of a live training run, as the lab shows them: G and the greedy policy's speed
// side by side, epsilon and alpha under them, one episode axis for all, with the run's new
// attempts and its exploration phase marked on each.
#pragma once

#include <imgui.h>

#include "ui/lab/lab_panel.h"
#include "ui/lab/trainer_thread.h"

namespace crawlerlab::lab {

// The one-line explanations shown on hover, for the panel and the docs alike.
extern const char* const kGExplanation;
extern const char* const kSpeedExplanation;

// Draws the four plots into `size` at the cursor; their rectangles go to ui.probe as
// "plot_g", "plot_speed", "plot_epsilon" and "plot_alpha".
void draw_training_curves(const TrainSnapshot& snap, LabUi& ui, ImVec2 size);

}  // namespace crawlerlab::lab
