// Sensors driven by hand (the studio's buttons, or any face that lets a person play the world):
// each sensor is off until a pulse or a switch turns it on.
//
// A pulse of length L given at time t holds the sensor true on [t, t + L), and in any case for the
// first read after it, so that a pulse shorter than a tick is seen by the executor once rather than
// lost between two ticks; a switch holds the value it was set to until it is set again. The clock is
// the run's (advance() before each tick), not the wall's, so pulses keep their length at any speed.
// Not thread-safe: the driver of the run owns it.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "exec/handlers.hpp"

namespace mnemo::sim {

class ManualSensors : public SensorHandler {
 public:
  explicit ManualSensors(const std::vector<std::string>& sensors);

  bool has(const std::string& sensor) const { return state_.count(sensor) != 0; }
  void advance(double time) { time_ = time; }
  double time() const { return time_; }
  // Throw std::invalid_argument for a sensor not given to the constructor, or a negative length.
  void pulse(const std::string& sensor, double seconds);
  void set(const std::string& sensor, bool value);

  bool read(const std::string& sensor) override;  // counts as the read a pulse waits for
  bool value(const std::string& sensor) const;    // what read() would say, without reading

 private:
  struct State {
    bool switched = false;
    double pulse_end = -1;   // the pulse holds while time < pulse_end
    bool unread = false;     // a pulse given and not yet read
  };
  State& at(const std::string& sensor);
  std::map<std::string, State> state_;
  double time_ = 0;
};

}  // namespace mnemo::sim
