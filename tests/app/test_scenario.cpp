// The scenario loader: defaults, the shipped files, and one exact message per
// malformed input of YAML syntax, keys and value types (the checks between
// keys, files, overrides, the round trip, the hash, relative paths and
// garbage: test_scenario_rules.cpp).

#include "scenario_test_support.hpp"

namespace ppfc::app {
namespace {

// ---------------------------------------------------------------- defaults

TEST_F(ScenarioTest, DefaultsEqualTheStructs) {
  const Scenario s = load("seed: 1\n");
  EXPECT_TRUE(same_settings(s, resolved_defaults("case")));
  EXPECT_EQ(s.name, "case");
  EXPECT_EQ(s.source_file, src());
  const Scenario d;
  EXPECT_EQ(s.path.area_mm2, d.path.area_mm2);
  EXPECT_EQ(s.controller.horizon, d.controller.horizon);
  EXPECT_EQ(s.sim.joint_bandwidth_hz, d.sim.joint_bandwidth_hz);
  EXPECT_EQ(s.skin.mesh, "");
}

TEST_F(ScenarioTest, EmptySectionsAndEmptyMapKeepDefaults) {
  EXPECT_TRUE(same_settings(load("{}\n"), resolved_defaults("case")));
  EXPECT_TRUE(same_settings(load("path:\nsim:\n  # nothing yet\n"), resolved_defaults("case")));
}

TEST_F(ScenarioTest, SchemaListsEveryKey) {
  const std::string help = describe_schema();
  for (const char* key : {"name", "seed", "robot.urdf", "skin.resolution_mm", "path.pattern",
                          "controller.integration", "layer_height.gain", "rangefinder.dropout_prob",
                          "sim.joint_damping_ratio"}) {
    EXPECT_NE(help.find(std::string("  ") + key + " ("), std::string::npos) << key;
  }
  EXPECT_NE(help.find("path.pattern (enum, raster | spiral | figure_eight), default raster"),
            std::string::npos);
}

// ---------------------------------------------------------- shipped files

TEST(ShippedScenarios, NominalNamesTheDefaults) {
  const std::string dir = std::string(PPFC_SOURCE_DIR) + "/scenarios/";
  const Scenario s = load_scenario(dir + "nominal.yaml");
  Scenario expected;
  expected.name = "nominal";
  expected.robot.urdf = std::string(PPFC_SOURCE_DIR) + "/assets/panda/panda_printhead.urdf";
  expected.robot.mjcf = std::string(PPFC_SOURCE_DIR) + "/scenes/panda_printhead.xml";
  EXPECT_TRUE(same_settings(s, expected)) << to_yaml(s);
  EXPECT_EQ(s.source_file, fs::path(dir + "nominal.yaml").lexically_normal().string());
}

TEST(ShippedScenarios, AllLoad) {
  const std::string dir = std::string(PPFC_SOURCE_DIR) + "/scenarios/";
  EXPECT_EQ(load_scenario(dir + "spiral.yaml").path.pattern, Pattern::spiral);
  EXPECT_EQ(load_scenario(dir + "figure_eight.yaml").path.pattern, Pattern::figure_eight);
  const Scenario s = load_scenario(dir + "short.yaml");
  EXPECT_EQ(s.name, "short");
  EXPECT_EQ(s.path.area_mm2, 60.0);
}

// ---------------------------------------------------------- syntax and text

TEST_F(ScenarioTest, YamlSyntaxErrorHasLineAndColumn) {
  EXPECT_EQ(error_of("path:\n  pattern: raster\n  area_mm2: [1, 2\n"),
            src() + ":4:1: invalid YAML: end of sequence flow not found");
  EXPECT_EQ(error_of("name: x\npath: a: b\n"), src() + ":2:8: invalid YAML: illegal map value");
  EXPECT_EQ(error_of("seed: 1\nname: \"abc"), src() + ":2:11: invalid YAML: illegal EOF in scalar");
  EXPECT_EQ(error_of("seed: 1\n  name: x\n"), src() + ":2:7: invalid YAML: illegal map value");
  EXPECT_EQ(error_of("seed: [1, 2]]\n"), src() + ":1:13: invalid YAML: illegal flow end");
  EXPECT_EQ(error_of("seed: *nowhere\n"),
            src() + ":1:7: invalid YAML: the referenced anchor is not defined");
}

TEST_F(ScenarioTest, TabIndentation) {
  EXPECT_EQ(error_of("path:\n\tpattern: raster\n"),
            src() + ":2:1: tab used for indentation: expected spaces, found a tab");
  EXPECT_EQ(error_of("path:\n  pattern: raster\n  \tarea_mm2: 5\n"),
            src() + ":3:3: tab used for indentation: expected spaces, found a tab");
  // a tab after the indentation separates, which is fine
  EXPECT_EQ(load("path:\n  pattern:\tspiral\n").path.pattern, Pattern::spiral);
}

TEST_F(ScenarioTest, EmptyOrNotAMap) {
  const std::string empty = ":1:1: expected a map of scenario sections, found an empty document";
  EXPECT_EQ(error_of(""), src() + empty);
  EXPECT_EQ(error_of("# only a comment\n\n"), src() + empty);
  EXPECT_EQ(error_of("- path\n- sim\n"),
            src() +
                ":1:1: expected a map of scenario sections at the top level, found a list of 2 "
                "items");
  EXPECT_EQ(error_of("hello\n"),
            src() + ":1:1: expected a map of scenario sections at the top level, found 'hello'");
  EXPECT_EQ(error_of("seed: 1\n---\nseed: 2\n"),
            src() + ":3:1: expected one YAML document, found 2");
}

TEST_F(ScenarioTest, BinaryGarbage) {
  EXPECT_EQ(error_of(std::string("\x7f"
                                 "ELF\x02\x01\x01\x00",
                                 8)),
            src() + ":1:1: expected text, found the control character 0x7f (a binary file?)");
  EXPECT_EQ(error_of("seed: 1\nname: \xff\xfe\n"),
            src() + ":2:7: expected UTF-8 text, found the byte 0xff (a binary file?)");
  EXPECT_EQ(error_of(std::string("seed: 1\0", 8)),
            src() + ":1:8: expected text, found the control character 0x00 (a binary file?)");
}

TEST_F(ScenarioTest, DeepNestingIsRefusedBeforeParsing) {
  EXPECT_EQ(error_of(std::string(100000, '[')),
            src() +
                ":1:33: expected at most 32 nested lists or maps, found more (nesting too "
                "deep)");
  EXPECT_EQ(error_of("seed: " + std::string(100000, '{')),
            src() +
                ":1:39: expected at most 32 nested lists or maps, found more (nesting too "
                "deep)");
  std::string dashes;
  for (int i = 0; i < 100000; ++i) dashes += "- ";
  EXPECT_EQ(error_of(dashes + "x\n"),
            src() +
                ":1:1: expected at most 32 nested list items on one line, found more (nesting "
                "too deep)");
  std::string indented = "a:\n";
  for (int i = 1; i < 300; ++i) indented += std::string(i, ' ') + "a:\n";
  EXPECT_EQ(error_of(indented), src() +
                                    ":130:129: expected at most 128 columns of indentation, "
                                    "found more (nesting too deep)");
  // brackets inside quotes and comments do not count
  const std::string brackets(40, '[');
  const Scenario s = load("skin:\n  mesh: '" + brackets + "x' # " + std::string(40, '{') + "\n");
  EXPECT_EQ(fs::path(s.skin.mesh).filename().string(), brackets + "x");
}

TEST_F(ScenarioTest, TagsAreRefused) {
  EXPECT_EQ(error_of("name: x\nskin:\n  mesh: !include other.yaml\n"),
            src() +
                ":3:9: key 'skin.mesh': expected a value without a tag, found the tag "
                "'!include' (scenario files include and run nothing)");
  EXPECT_EQ(error_of("seed: !!python/object:os.system 1\n"),
            src() +
                ":1:7: key 'seed': expected a value without a tag, found the tag "
                "'!!python/object:os.system' (scenario files include and run nothing)");
}

// ---------------------------------------------------------------- keys

TEST_F(ScenarioTest, DuplicateKeys) {
  EXPECT_EQ(error_of("path:\n  area_mm2: 800\n  line_spacing_mm: 2\n  area_mm2: 900\n"),
            src() +
                ":4:3: key 'path.area_mm2': expected each key once, found it again (first at "
                "line 2, column 3)");
  EXPECT_EQ(error_of("path: {}\nseed: 2\npath:\n  area_mm2: 9\n"),
            src() +
                ":3:1: key 'path': expected each key once, found it again (first at line 1, "
                "column 1)");
  EXPECT_EQ(error_of("path: {area_mm2: 1, area_mm2: 2}\n"),
            src() +
                ":1:21: key 'path.area_mm2': expected each key once, found it again (first at "
                "line 1, column 8)");
}

TEST_F(ScenarioTest, UnknownKeysSuggestTheClosest) {
  EXPECT_EQ(
      error_of("path:\n  line_spcing_mm: 2\n"),
      src() + ":2:3: key 'path.line_spcing_mm': unknown key, did you mean 'line_spacing_mm'?");
  EXPECT_EQ(error_of("pth:\n  pattern: raster\n"),
            src() + ":1:1: key 'pth': unknown key, did you mean 'path'?");
  EXPECT_EQ(error_of("path:\n  horizon: 8\n"),
            src() + ":2:3: key 'path.horizon': unknown key, did you mean 'controller.horizon'?");
  EXPECT_EQ(error_of("sim:\n  colour: red\n"),
            src() +
                ":2:3: key 'sim.colour': unknown key, expected one of timestep_ms, "
                "time_limit_s, max_path_deviation_mm, max_path_deviation_s, "
                "max_gap_deviation_mm, max_gap_error_mm, max_gap_error_s, min_path_coverage, "
                "plant, friction, "
                "joint_bandwidth_hz, joint_damping_ratio, friction_compensation, "
                "command_latency_ms");
  EXPECT_EQ(
      error_of("output_dir: /tmp/x\n"),
      src() +
          ":1:1: key 'output_dir': unknown key, expected one of name, seed, robot, skin, "
          "calibration, scan, patient, path, controller, clik, layer_height, rangefinder, sim, "
          "robot_error, encoder, elasticity, extruder, layers");
  EXPECT_EQ(error_of("? [a, b]\n: 1\n"),
            src() + ":1:3: expected a key name, found a list of 2 items");
}

// ------------------------------------------------------------ value types

TEST_F(ScenarioTest, WrongTypes) {
  EXPECT_EQ(error_of("path:\n  area_mm2: big\n"),
            src() + ":2:13: key 'path.area_mm2': expected a positive number, found 'big'");
  EXPECT_EQ(error_of("path:\n  area_mm2: \"800\"\n"),
            src() +
                ":2:13: key 'path.area_mm2': expected a positive number, found the string "
                "'800'");
  EXPECT_EQ(error_of("path:\n  area_mm2: [800]\n"),
            src() +
                ":2:13: key 'path.area_mm2': expected a positive number, found a list of 1 "
                "item");
  EXPECT_EQ(error_of("path:\n  area_mm2:\n"),
            src() + ":2:3: key 'path.area_mm2': expected a positive number, found nothing");
  EXPECT_EQ(error_of("calibration:\n  translation_mm: {x: 1}\n"),
            src() +
                ":2:19: key 'calibration.translation_mm': expected a list of 3 numbers, found "
                "a map");
  EXPECT_EQ(error_of("calibration:\n  translation_mm: [1, x, 3]\n"),
            src() + ":2:23: key 'calibration.translation_mm[1]': expected a number, found 'x'");
  EXPECT_EQ(error_of("path: 5\n"),
            src() + ":1:7: key 'path': expected a map of path settings, found '5'");
  EXPECT_EQ(error_of("sim:\n  friction: yes\n"),
            src() + ":2:13: key 'sim.friction': expected true or false, found 'yes'");
  EXPECT_EQ(error_of("controller:\n  horizon: 8.5\n"),
            src() +
                ":2:12: key 'controller.horizon': expected an integer in [1, 1000], found "
                "'8.5'");
  EXPECT_EQ(error_of("seed: -1\n"),
            src() + ":1:7: key 'seed': expected an integer in [0, 2^64 - 1], found '-1'");
  EXPECT_EQ(error_of("seed: 18446744073709551616\n"),
            src() +
                ":1:7: key 'seed': expected an integer in [0, 2^64 - 1], found "
                "18446744073709551616");
  EXPECT_EQ(error_of("name: ../../etc\n"),
            src() +
                ":1:7: key 'name': expected a name of letters, digits, '_', '-' and '.' (at "
                "most 64, not starting with '.' or '-'), found '../../etc'");
  EXPECT_EQ(error_of("robot:\n  tool_link: \"panda tool\"\n"),
            src() +
                ":2:14: key 'robot.tool_link': expected a name without spaces, found the "
                "string 'panda tool'");
}

TEST_F(ScenarioTest, NonFiniteNumbers) {
  EXPECT_EQ(error_of("path:\n  speed_mm_s: .nan\n"),
            src() + ":2:15: key 'path.speed_mm_s': expected a finite number, found .nan");
  EXPECT_EQ(error_of("path:\n  speed_mm_s: .inf\n"),
            src() + ":2:15: key 'path.speed_mm_s': expected a finite number, found .inf");
  EXPECT_EQ(error_of("calibration:\n  translation_mm: [1, -.Inf, 0]\n"),
            src() +
                ":2:23: key 'calibration.translation_mm[1]': expected a finite number, found "
                "-.Inf");
  EXPECT_EQ(error_of("path:\n  speed_mm_s: 1e999\n"),
            src() + ":2:15: key 'path.speed_mm_s': expected a finite number, found 1e999");
}

TEST_F(ScenarioTest, RangesOfSingleKeys) {
  EXPECT_EQ(error_of("path:\n  line_spacing_mm: 0\n"),
            src() + ":2:20: key 'path.line_spacing_mm': expected a positive number, found 0");
  EXPECT_EQ(error_of("sim:\n  timestep_ms: -1\n"),
            src() + ":2:16: key 'sim.timestep_ms': expected a positive number, found -1");
  EXPECT_EQ(error_of("rangefinder:\n  rate_hz: 0\n"),
            src() + ":2:12: key 'rangefinder.rate_hz': expected a positive number, found 0");
  EXPECT_EQ(error_of("rangefinder:\n  dropout_prob: 1.5\n"),
            src() +
                ":2:17: key 'rangefinder.dropout_prob': expected a probability in [0, 1], "
                "found 1.5");
  EXPECT_EQ(error_of("rangefinder:\n  dropout_prob: -0.1\n"),
            src() +
                ":2:17: key 'rangefinder.dropout_prob': expected a probability in [0, 1], "
                "found -0.1");
  EXPECT_EQ(error_of("controller:\n  horizon: 0\n"),
            src() + ":2:12: key 'controller.horizon': expected an integer in [1, 1000], found 0");
  EXPECT_EQ(error_of("controller:\n  k_d: -1\n"),
            src() + ":2:8: key 'controller.k_d': expected a number >= 0, found -1");
  EXPECT_EQ(error_of("controller:\n  k_u: 0\n"),
            src() + ":2:8: key 'controller.k_u': expected a positive number, found 0");
  EXPECT_EQ(error_of("skin:\n  orientation_deg: [0, 0, 400]\n"),
            src() +
                ":2:27: key 'skin.orientation_deg[2]': expected a number in [-360, 360], "
                "found 400");
  EXPECT_EQ(error_of("sim:\n  joint_bandwidth_hz: 200\n"),
            src() +
                ":2:23: key 'sim.joint_bandwidth_hz': expected a joint loop the physics step "
                "can run stably: sim.joint_bandwidth_hz at most 105.5 Hz at sim.timestep_ms 1 "
                "and sim.joint_damping_ratio 1 (the loop samples its error once per physics "
                "step), found 200");
  EXPECT_EQ(error_of("sim:\n  command_latency_ms: 6\n"),
            src() + ":2:23: key 'sim.command_latency_ms': expected a number in [0, 5], found 6");
  EXPECT_EQ(error_of("sim:\n  plant: ideal\n"),
            src() + ":2:10: key 'sim.plant': expected one of mujoco, kinematic, found 'ideal'");
  EXPECT_EQ(error_of("controller:\n  previous_input: raw\n"),
            src() +
                ":2:19: key 'controller.previous_input': expected one of applied, optimizer, "
                "commanded, found 'raw'");
}

TEST_F(ScenarioTest, VectorLengths) {
  EXPECT_EQ(error_of("calibration:\n  translation_mm: [1, 2]\n"),
            src() +
                ":2:19: key 'calibration.translation_mm': expected a list of 3 numbers, found "
                "a list of 2 items");
  // one number per joint: how many the chain has, build_world checks
  EXPECT_EQ(
      error_of("robot:\n  initial_q: []\n"),
      src() + ":2:14: key 'robot.initial_q': expected a list of numbers, found a list of 0 items");
  EXPECT_EQ(error_of("path:\n  centre_mm: 3\n"),
            src() + ":2:14: key 'path.centre_mm': expected a list of 2 numbers, found '3'");
}

TEST_F(ScenarioTest, UnknownEnumValues) {
  EXPECT_EQ(error_of("path:\n  pattern: hexagon\n"),
            src() +
                ":2:12: key 'path.pattern': expected one of raster, spiral, figure_eight, "
                "found 'hexagon'");
  EXPECT_EQ(error_of("path:\n  pattern: sprial\n"),
            src() +
                ":2:12: key 'path.pattern': expected one of raster, spiral, figure_eight, "
                "found 'sprial' (did you mean 'spiral'?)");
  EXPECT_EQ(error_of("controller:\n  integration: measured\n"),
            src() +
                ":2:16: key 'controller.integration': expected one of measured_velocity, "
                "previous_command, found 'measured'");
}

}  // namespace
}  // namespace ppfc::app
