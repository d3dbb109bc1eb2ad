// libFuzzer harness: the command-file reader on arbitrary bytes. Any input
// must either give a schedule whose rows are finite and strictly increasing
// in time (CommandSchedule checks both) or raise InputError.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "runner/command_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const trike::CommandSchedule schedule = trike::parse_command_csv(in, "fuzz.csv");
    // The hold must answer finitely everywhere, before, between and after rows.
    for (double t : {schedule.start_time_s() - 1.0, schedule.start_time_s(), schedule.end_time_s(),
                     0.5 * (schedule.start_time_s() + schedule.end_time_s()), schedule.end_time_s() + 1.0}) {
      const trike::Actuation a = schedule.at(t);
      if (!std::isfinite(a.drive_torque_Nm) || !std::isfinite(a.steer_cmd_rad)) std::abort();
    }
  } catch (const trike::InputError&) {
  }
  return 0;
}
