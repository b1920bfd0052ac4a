// Swing events (golfer.h SwingEvent) as Simbody TriggeredEventHandlers: the
// integrator watches each witness for a sign change and localises it to
// the event's time window; the swing loop then hands the event to
// System::handleEvents, which calls handleEvent below.
#include "golfer/system_impl.h"

namespace golfdrive::golfer {
namespace {

class SwingEventHandler : public SimTK::TriggeredEventHandler {
public:
  SwingEventHandler(const GolferSystem& golfer, const SwingEvent& event)
      : SimTK::TriggeredEventHandler(SimTK::Stage::Position), m_golfer(golfer), m_event(event) {
    SimTK::EventTriggerInfo& info = getTriggerInfo();
    info.setTriggerOnFallingSignTransition(event.direction != SwingEvent::Direction::Rising);
    info.setTriggerOnRisingSignTransition(event.direction != SwingEvent::Direction::Falling);
    info.setRequiredLocalizationTimeWindow(event.localisation_window_s);
  }

  SimTK::Real getValue(const SimTK::State& s) const override { return m_event.witness(m_golfer, s); }

  void handleEvent(SimTK::State& s, SimTK::Real, bool& should_terminate) const override {
    if (s.getTime() < m_event.earliest_s || !m_event.on_event) return;
    m_golfer.system().realize(s, SimTK::Stage::Velocity);
    if (m_event.on_event(m_golfer, s)) should_terminate = true;
  }

private:
  const GolferSystem& m_golfer;
  SwingEvent m_event;
};

}  // namespace

void addEventHandlers(GolferSystem& golfer, GolferSystem::Impl& g) {
  for (const SwingEvent& e : g.events) {
    if (!e.witness) throw std::invalid_argument("swing event '" + e.name + "' has no witness");
    if (!(e.localisation_window_s > 0.0))
      throw std::invalid_argument("swing event '" + e.name + "' needs a positive time window");
    g.system.addEventHandler(new SwingEventHandler(golfer, e));  // the system owns it
  }
}

}  // namespace golfdrive::golfer
