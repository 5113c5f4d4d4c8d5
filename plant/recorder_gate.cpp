#include "plant/recorder_gate.h"

#include <cstdio>

namespace rovsim {

void RecorderGate::update(std::uint64_t id, double progress, bool ready, bool finished) {
  Recorder& r = recorders_[id];
  if (progress > r.progress) r.progress = progress;  // reports may arrive out of order
  r.ready = r.ready || ready;
  r.finished = r.finished || finished;
}

int RecorderGate::ready_count() const {
  int n = 0;
  for (const auto& [id, r] : recorders_) n += (r.ready || r.finished) ? 1 : 0;
  return n;
}

const RecorderGate::Recorder* RecorderGate::slowest() const {
  const Recorder* out = nullptr;
  for (const auto& [id, r] : recorders_) {
    if (!r.ready || r.finished) continue;
    if (out == nullptr || r.progress < out->progress) out = &r;
  }
  return out;
}

bool RecorderGate::allows(double t) const {
  if (required_ <= 0) return true;
  if (ready_count() < required_) return false;
  const Recorder* r = slowest();
  return r == nullptr || t - r->progress <= lead_s_ + 1e-9;
}

std::string RecorderGate::waiting_for(double t) const {
  if (allows(t)) return "";
  char text[160];
  const int ready = ready_count();
  if (ready < required_) {
    std::snprintf(text, sizeof(text), "%d of %d recorder%s ready", ready, required_,
                  required_ == 1 ? "" : "s");
  } else {
    std::snprintf(text, sizeof(text), "the slowest recorder at t = %.3f s", slowest()->progress);
  }
  return text;
}

}  // namespace rovsim
