// Tests of plant/plant_checkpoint.h and PlantSimulator::snapshot/restore: a run continued from a
// checkpoint is the same run, bit for bit; a damaged file is refused with its path and line.
#include "plant/plant_checkpoint.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "vehicle/thruster_layout.h"

namespace rovsim {
namespace {

std::string temp_path(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/plant_checkpoint_test";
  std::filesystem::create_directories(dir);
  return dir + "/" + name;
}

std::string read_file_text(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

PlantSimulator make_plant(double time_constant = 0.1) {
  return PlantSimulator(VehicleModel(VehicleParams{}), ThrusterLayout::paper_default(),
                        time_constant);
}

PlantInputs some_inputs() {
  PlantInputs in = PlantInputs::idle(8);
  in.thrust_command << 3000, -1000, 500, 2500, -4000, 1200, 0, 800;
  in.current_ned << 0.2, -0.1, 0.0;
  in.external_wrench_body << 100, -50, 20, 5, -3, 10;
  return in;
}

// Stepping on from a restored snapshot gives exactly what stepping on without a stop gives.
TEST(PlantCheckpointTest, ARestoredPlantContinuesBitForBit) {
  PlantSimulator plant = make_plant();
  const PlantInputs in = some_inputs();
  for (int k = 0; k < 1500; ++k) plant.step(in, 1e-3);
  const std::string path = temp_path("continue.checkpoint");
  PlantCheckpoint written;
  written.domain_id = 7;
  written.vehicle_id = 2;
  written.state_seq = 299;
  written.command_scale = 0.75;
  written.state = plant.snapshot();
  write_plant_checkpoint(path, written);

  const std::optional<PlantCheckpoint> read = read_plant_checkpoint(path);
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(read->domain_id, 7);
  EXPECT_EQ(read->vehicle_id, 2u);
  EXPECT_EQ(read->state_seq, 299u);
  EXPECT_EQ(read->command_scale, 0.75);
  PlantSimulator resumed = make_plant();
  resumed.restore(read->state);
  EXPECT_EQ(resumed.time(), plant.time());
  EXPECT_EQ(resumed.thrust(), plant.thrust());
  for (int k = 0; k < 500; ++k) {
    plant.step(in, 1e-3);
    resumed.step(in, 1e-3);
  }
  EXPECT_EQ(resumed.eta(), plant.eta());  // exactly: the shortest text round-trips every double
  EXPECT_EQ(resumed.nu(), plant.nu());
  EXPECT_EQ(resumed.thrust(), plant.thrust());  // the thruster lag state came along
  EXPECT_NEAR(resumed.time(), 2.0, 1e-9);
}

// The tethered plant of the paper's vehicle in a current: a 30 m cable of 30 segments from a
// fixed top.
PlantSimulator tethered_plant(int segments = 30) {
  PlantSimulator plant = make_plant();
  TetherParams cable;
  cable.length_m = 30.0;
  cable.segments = segments;
  cable.top.points = {{0.0, Vector3d(-10.0, 0.0, 0.0)}};
  plant.attach_tether(cable, Vector3d(0.5, 0.0, 0.0), 1025.0, 9.80665);
  return plant;
}

// Proves a resumed tethered plant keeps its cable (issue 30): after 1.5 s (a multiple of the
// water's 50 Hz, so the uninterrupted run asks the water at the same step), the checkpoint
// file carries every node's position and velocity; a new plant with the same cable restored
// from it has the cable's shape and motion, not a straight line at rest, and 0.5 s later it is
// where the uninterrupted run is, bit for bit, vehicle and nodes. A checkpoint of another cable
// (other segments) or of none lays the cable straight and at rest from the restored pose.
TEST(PlantCheckpointTest, ATetheredPlantResumesItsCable) {
  PlantSimulator plant = tethered_plant();
  const PlantInputs in = some_inputs();
  for (int k = 0; k < 1500; ++k) plant.step(in, 1e-3);
  const std::string path = temp_path("tether.checkpoint");
  PlantCheckpoint written;
  written.state = plant.snapshot();
  ASSERT_EQ(written.state.tether_positions.size(), 31u);
  write_plant_checkpoint(path, written);
  const std::optional<PlantCheckpoint> read = read_plant_checkpoint(path);
  ASSERT_TRUE(read.has_value());
  ASSERT_EQ(read->state.tether_positions.size(), 31u);
  EXPECT_EQ(read->state.tether_positions, plant.tether()->positions());
  EXPECT_EQ(read->state.tether_velocities, plant.tether()->velocities());

  PlantSimulator resumed = tethered_plant();
  resumed.restore(read->state);
  EXPECT_TRUE(resumed.tether_restored());
  EXPECT_EQ(resumed.tether()->positions(), plant.tether()->positions());
  double speed = 0.0;
  for (const Vector3d& v : resumed.tether()->velocities()) speed = std::max(speed, v.norm());
  EXPECT_GT(speed, 1e-3) << "the cable's motion came along";
  for (int k = 0; k < 500; ++k) {
    plant.step(in, 1e-3);
    resumed.step(in, 1e-3);
  }
  EXPECT_EQ(resumed.eta(), plant.eta());
  EXPECT_EQ(resumed.nu(), plant.nu());
  EXPECT_EQ(resumed.tether()->positions(), plant.tether()->positions());
  EXPECT_EQ(resumed.tether()->velocities(), plant.tether()->velocities());

  PlantSimulator other = tethered_plant(20);
  other.restore(read->state);
  EXPECT_FALSE(other.tether_restored());
  const TetherEnds ends = other.tether_ends();
  EXPECT_EQ(other.tether()->positions().front(), ends.top);
  EXPECT_NEAR((other.tether()->positions().back() - ends.bottom).norm(), 0.0, 1e-12);
  for (const Vector3d& v : other.tether()->velocities()) EXPECT_EQ(v, Vector3d::Zero());
  PlantSnapshot none = read->state;
  none.tether_positions.clear();
  none.tether_velocities.clear();
  PlantSimulator fresh = tethered_plant();
  fresh.restore(none);
  EXPECT_FALSE(fresh.tether_restored());
  // A checkpoint without a tether is what it was: no tether lines in the file.
  PlantCheckpoint untethered;
  untethered.state = make_plant().snapshot();
  write_plant_checkpoint(path, untethered);
  EXPECT_EQ(read_file_text(path).find("tether"), std::string::npos);
  // A NaN node is refused.
  PlantSnapshot bad = read->state;
  bad.tether_velocities[4].x() = std::nan("");
  EXPECT_THROW(tethered_plant().restore(bad), std::invalid_argument);
}

// No file: nothing to resume, not an error.
TEST(PlantCheckpointTest, NoFileIsNoCheckpoint) {
  EXPECT_FALSE(read_plant_checkpoint(temp_path("does-not-exist")).has_value());
}

// A file cut short (no `end`), a wrong count, a NaN, a thruster count out of range or unlike its
// lines, or a foreign file is refused, naming the path and what is wrong.
TEST(PlantCheckpointTest, DamagedFilesAreRefusedWithTheirReason) {
  const std::string path = temp_path("damaged.checkpoint");
  PlantCheckpoint c;
  c.state = make_plant().snapshot();
  write_plant_checkpoint(path, c);
  std::string whole;
  {
    std::ifstream in(path);
    whole.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto refused = [&](const std::string& text, const std::string& reason) {
    std::ofstream(path, std::ios::trunc) << text;
    try {
      read_plant_checkpoint(path);
      ADD_FAILURE() << "accepted:\n" << text;
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      EXPECT_NE(what.find(reason), std::string::npos) << what;
    }
  };
  refused(whole.substr(0, whole.size() / 2), "ends before its `end` line");
  std::string nan = whole;
  nan.replace(nan.find("time "), std::string("time 0").size(), "time nan");
  refused(nan, "(time): 'nan' is not a finite number");
  std::string short_nu = whole;
  short_nu.replace(short_nu.find("nu "), 3, "nu 1 ");  // 7 values
  refused(short_nu, "(nu): 6 values expected, got 7");
  refused("hello\nend\n", "does not start with `rovsim-plant-checkpoint 2`");
  std::string many = whole;
  many.replace(many.find("thrusters 8"), std::string("thrusters 8").size(), "thrusters 17");
  refused(many, "thrusters is not a count from 4 to 16");
  std::string fewer = whole;
  fewer.replace(fewer.find("thrusters 8"), std::string("thrusters 8").size(), "thrusters 6");
  refused(fewer, "(thrust_output): 6 values expected, got 8");
}

// restore() refuses what no step of this vehicle could have produced.
TEST(PlantCheckpointTest, RestoreRefusesAnImpossibleState) {
  PlantSimulator plant = make_plant();
  PlantSnapshot s = plant.snapshot();
  s.attitude.coeffs() *= 2.0;
  EXPECT_THROW(plant.restore(s), std::invalid_argument);
  s = plant.snapshot();
  s.nu[3] = NAN;
  EXPECT_THROW(plant.restore(s), std::invalid_argument);
  s = plant.snapshot();
  s.time = -1.0;
  EXPECT_THROW(plant.restore(s), std::invalid_argument);
  s = plant.snapshot();  // another vehicle's checkpoint: six thrusters for this eight
  s.thrust = ThrustVector::Zero(6);
  s.thrust_output = ThrustVector::Zero(6);
  EXPECT_THROW(plant.restore(s), std::invalid_argument);
}

// The default path tells domains and vehicles apart.
TEST(PlantCheckpointTest, DefaultPathNamesDomainAndVehicle) {
  EXPECT_NE(default_plant_checkpoint_path(3, 4).find("plant-domain3-vehicle4.checkpoint"),
            std::string::npos);
  EXPECT_NE(default_plant_checkpoint_path(3, 4), default_plant_checkpoint_path(3, 5));
}

// $TMPDIR when it is set; otherwise memory (/dev/shm), where a write costs no journal.
TEST(PlantCheckpointTest, DefaultPathIsInTmpdirElseInDevShm) {
  const char* saved = std::getenv("TMPDIR");
  const std::string kept = saved != nullptr ? saved : "";
  setenv("TMPDIR", "/some/dir", 1);
  EXPECT_EQ(default_plant_checkpoint_path(3, 4).rfind("/some/dir/rovsim/", 0), 0u);
  unsetenv("TMPDIR");
  const std::string memory = std::filesystem::is_directory("/dev/shm") ? "/dev/shm/" : "/tmp/";
  EXPECT_EQ(default_plant_checkpoint_path(3, 4).rfind(memory + "rovsim/", 0), 0u)
      << default_plant_checkpoint_path(3, 4);
  if (saved != nullptr) setenv("TMPDIR", kept.c_str(), 1);
}

// The keeper writes at most once per period, and a clean stop removes the file.
TEST(PlantCheckpointTest, KeeperThrottlesAndRemoves) {
  const std::string path = temp_path("keeper.checkpoint");
  PlantCheckpointKeeper keeper(path, 0.02);
  PlantCheckpoint c;
  c.state = make_plant().snapshot();
  EXPECT_TRUE(keeper.maybe_write(c, 10.0));
  EXPECT_FALSE(keeper.maybe_write(c, 10.01));
  EXPECT_TRUE(keeper.maybe_write(c, 10.021));
  EXPECT_EQ(keeper.writes(), 2u);
  EXPECT_TRUE(read_plant_checkpoint(path).has_value());
  keeper.remove();
  EXPECT_FALSE(read_plant_checkpoint(path).has_value());
}

// The keeper writes over its spare file and swaps the two files' names: each read after a write
// gives that write, whole (a shorter checkpoint after a longer one, a tether's nodes there and
// then gone), and a clean stop removes both files.
TEST(PlantCheckpointTest, KeeperSwapsItsTwoFilesAndEachReadIsTheLatestWrite) {
  const std::string path = temp_path("swap.checkpoint");
  std::filesystem::remove(path);
  std::filesystem::remove(path + ".tmp");
  PlantCheckpointKeeper keeper(path, 0.02);
  PlantCheckpoint c;
  c.state = make_plant().snapshot();
  for (int i = 0; i < 5; ++i) {
    c.state_seq = 100 + static_cast<std::uint64_t>(i);
    c.state.time = 0.125 * i;
    c.state.tether_positions.clear();
    c.state.tether_velocities.clear();
    if (i % 2 == 1) {  // a longer file every other time
      for (int n = 0; n < 20; ++n) {
        c.state.tether_positions.emplace_back(n, 0.5 * n, 1.0 / (n + 3.0));
        c.state.tether_velocities.emplace_back(0.0, -n, 0.25);
      }
    }
    ASSERT_TRUE(keeper.maybe_write(c, 10.0 + i));
    const std::optional<PlantCheckpoint> back = read_plant_checkpoint(path);
    ASSERT_TRUE(back.has_value()) << "write " << i;
    EXPECT_EQ(back->state_seq, c.state_seq) << "write " << i;
    EXPECT_EQ(back->state.time, c.state.time) << "write " << i;
    EXPECT_EQ(back->state.tether_positions.size(), c.state.tether_positions.size())
        << "write " << i;
  }
  EXPECT_EQ(keeper.writes(), 5u);
  keeper.remove();
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

}  // namespace
}  // namespace rovsim
