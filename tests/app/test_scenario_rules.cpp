// The scenario loader: the checks between keys, the files a scenario names,
// --set overrides, the YAML round trip, the hash, relative paths, and
// garbage that must never crash it.

#include "scenario_test_support.hpp"

namespace ppfc::app {
namespace {

// ------------------------------------------------------------ cross checks

TEST_F(ScenarioTest, CrossFieldChecks) {
  EXPECT_EQ(error_of("path:\n  point_spacing_mm: 3\n"),
            src() +
                ":2:21: key 'path.point_spacing_mm': expected less than path.line_spacing_mm "
                "(2) for a raster, found 3");
  // the key set last is the one blamed
  EXPECT_EQ(error_of("path:\n  point_spacing_mm: 1\n  line_spacing_mm: 0.5\n"),
            src() +
                ":3:20: key 'path.line_spacing_mm': expected greater than "
                "path.point_spacing_mm (1) for a raster, found 0.5");
  EXPECT_EQ(error_of("rangefinder:\n  min_range_mm: 60\n"),
            src() +
                ":2:17: key 'rangefinder.min_range_mm': expected less than "
                "rangefinder.max_range_mm (50), found 60");
  EXPECT_EQ(error_of("controller:\n  dt_ms: 10.5\n"),
            src() +
                ":2:10: key 'controller.dt_ms': expected a multiple of sim.timestep_ms (1), "
                "found 10.5");
  EXPECT_EQ(error_of("sim:\n  timestep_ms: 3\n"),
            src() +
                ":2:16: key 'sim.timestep_ms': expected a divisor of controller.dt_ms (10), "
                "found 3");
  EXPECT_EQ(error_of("controller:\n  time_limit_ms: 20\n"),
            src() +
                ":2:18: key 'controller.time_limit_ms': expected at most controller.dt_ms "
                "(10) (a solve must end within a control period), found 20");
  EXPECT_EQ(error_of("rangefinder:\n  rate_hz: 2000\n"),
            src() +
                ":2:12: key 'rangefinder.rate_hz': expected at most 1000, one sample per "
                "sim.timestep_ms (1 ms), found 2000");
  EXPECT_EQ(error_of("layer_height:\n  target_mm: 60\n"),
            src() +
                ":2:14: key 'layer_height.target_mm': expected less than "
                "rangefinder.max_range_mm (50) (the rangefinder must see the target gap), found "
                "60");
  const std::string arm = "skin: {length_mm: 120, semi_axis_y_mm: 45, semi_axis_z_mm: 35}\n";
  EXPECT_EQ(error_of(arm + "path:\n  area_mm2: 20000\n"),
            src() +
                ":3:13: key 'path.area_mm2': expected the raster (141.4 x 141.4 mm around "
                "path.centre_mm) to fit on the skin's top (120 x 90 mm), found 20000");
  EXPECT_EQ(error_of(arm + "path:\n  pattern: figure_eight\n  centre_mm: [45, 0]\n"),
            src() +
                ":4:14: key 'path.centre_mm': expected the figure eight (40 x 20 mm around "
                "path.centre_mm) to fit on the skin's top (120 x 90 mm), found [45, 0]");
  EXPECT_EQ(error_of(arm + "skin:\n  resolution_mm: 0.001\n"),
            src() +
                ":2:1: key 'skin': expected each key once, found it again (first at line 1, "
                "column 1)");
  EXPECT_EQ(error_of("skin:\n  resolution_mm: 0.001\n  length_mm: 120\n  semi_axis_y_mm: 45\n"
                     "  semi_axis_z_mm: 35\n"),
            src() +
                ":2:18: key 'skin.resolution_mm': expected at most 2e+07 mesh vertices, not "
                "about 3.028e+10, found 0.001");
  // a sensor off the nozzle measures something else: no range check against the gap
  EXPECT_EQ(load("layer_height:\n  target_mm: 45\nrangefinder:\n  offset_mm: [0, 0, -10]\n")
                .layer_height.target_mm,
            45.0);
}

// ------------------------------------------------------------------ files

TEST_F(ScenarioTest, MeshFiles) {
  EXPECT_EQ(error_of("skin:\n  source: mesh\n"),
            src() +
                ":2:11: key 'skin.mesh': expected a mesh file (STL or OBJ) since skin.source "
                "is mesh, found nothing");
  const std::string missing = (root() / "scenarios/nowhere.stl").string();
  EXPECT_EQ(error_of("skin:\n  source: mesh\n  mesh: nowhere.stl\n"),
            src() + ":3:9: key 'skin.mesh': expected an existing mesh file, found \"" + missing +
                "\" (no such file)");
  EXPECT_EQ(error_of("skin:\n  source: mesh\n  mesh: arm.ply\n"),
            src() + ":3:9: key 'skin.mesh': expected an STL or OBJ file, found \"" +
                (root() / "scenarios/arm.ply").string() + "\"");
  write_file(root() / "meshes/arm.stl", "solid arm\nendsolid arm\n");
  const Scenario s = load("skin:\n  source: mesh\n  mesh: ../meshes/arm.stl\n");
  EXPECT_EQ(s.skin.mesh, (root() / "meshes/arm.stl").string());
  // a mesh named while the skin is generated is ignored, not checked
  EXPECT_EQ(load("skin:\n  mesh: nowhere.stl\n").skin.source, SkinSource::generated);
}

TEST_F(ScenarioTest, RobotFiles) {
  EXPECT_EQ(error_of("robot:\n  urdf: missing.urdf\n"),
            src() + ":2:9: key 'robot.urdf': expected an existing URDF file, found \"" +
                (root() / "scenarios/missing.urdf").string() + "\" (no such file)");
  EXPECT_EQ(error_of("robot:\n  mjcf: ../scenes\n"),
            src() + ":2:9: key 'robot.mjcf': expected an existing MJCF file, found \"" +
                (root() / "scenes").string() + "\" (not a regular file)");
  // the defaults, from a folder without the robot files next to it
  const fs::path lonely = root() / "elsewhere/deeper/case.yaml";
  try {
    load_scenario_string("seed: 1\n", lonely.string());
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              lonely.string() + ": key 'robot.urdf': expected an existing URDF file, found \"" +
                  (root() / "elsewhere/assets/panda/panda_printhead.urdf").string() +
                  "\" (no such file), the default, relative to the scenario's folder");
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.key(), "robot.urdf");
  }
}

TEST_F(ScenarioTest, ScenarioFileItself) {
  const std::string missing = (root() / "scenarios/none.yaml").string();
  try {
    load_scenario(missing);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": expected a scenario file, found no such file");
  }
  try {
    load_scenario((root() / "scenarios").string());
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              (root() / "scenarios").string() + ": expected a scenario file, found a directory");
  }
  const fs::path empty = root() / "scenarios/empty.yaml";
  write_file(empty, "");
  EXPECT_THROW(load_scenario(empty.string()), ScenarioError);
}

TEST_F(ScenarioTest, ErrorCarriesItsParts) {
  try {
    load("path:\n  pattern: hexagon\n");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), src());
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.column(), 12);
    EXPECT_EQ(e.key(), "path.pattern");
    EXPECT_EQ(e.detail(), "expected one of raster, spiral, figure_eight, found 'hexagon'");
    const ppfc::Error& base = e;  // one error type at the edges
    EXPECT_NE(std::string(base.what()).find("hexagon"), std::string::npos);
  }
}

// --------------------------------------------------------------- overrides

TEST_F(ScenarioTest, OverridesScalarsVectorsEnums) {
  const Scenario s = load("path:\n  pattern: raster\n  speed_mm_s: 5\n",
                          {"seed=7", "path.pattern=spiral", "calibration.translation_mm=[1,0,-2]",
                           "path.speed_mm_s=4.5", "sim.friction=false", "name=probe-1"});
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.path.pattern, Pattern::spiral);
  EXPECT_EQ(s.calibration.translation_mm, (Vec3{1.0, 0.0, -2.0}));
  EXPECT_EQ(s.path.speed_mm_s, 4.5);
  EXPECT_FALSE(s.sim.friction);
  EXPECT_EQ(s.name, "probe-1");
  // a whole section at once, and the last assignment wins
  const Scenario t =
      load("seed: 1\n", {"path={pattern: figure_eight, area_mm2: 500}", "seed=3", "seed=4"});
  EXPECT_EQ(t.path.pattern, Pattern::figure_eight);
  EXPECT_EQ(t.path.area_mm2, 500.0);
  EXPECT_EQ(t.seed, 4u);
}

TEST_F(ScenarioTest, OverrideErrors) {
  EXPECT_EQ(error_of("seed: 1\n", {"rangefinder.dropout_prob=1.5"}),
            "--set: key 'rangefinder.dropout_prob': expected a probability in [0, 1], found 1.5");
  EXPECT_EQ(error_of("seed: 1\n", {"path.patern=spiral"}),
            "--set: key 'path.patern': unknown key, did you mean 'path.pattern'?");
  EXPECT_EQ(error_of("seed: 1\n", {"path.pattern=hexagon"}),
            "--set: key 'path.pattern': expected one of raster, spiral, figure_eight, found "
            "'hexagon'");
  EXPECT_EQ(error_of("seed: 1\n", {"calibration.translation_mm=[1,0]"}),
            "--set: key 'calibration.translation_mm': expected a list of 3 numbers, found a list "
            "of 2 items");
  EXPECT_EQ(error_of("seed: 1\n", {"calibration.translation_mm=[1,0,x]"}),
            "--set: key 'calibration.translation_mm[2]': expected a number, found 'x'");
  EXPECT_EQ(error_of("seed: 1\n", {"calibration.translation_mm=[1,0"}),
            "--set: key 'calibration.translation_mm': expected a YAML value, found \"[1,0\" "
            "(invalid YAML: end of sequence flow not found)");
  EXPECT_EQ(error_of("seed: 1\n", {"seed"}), "--set: expected key.path=value, found \"seed\"");
  EXPECT_EQ(error_of("seed: 1\n", {"seed="}),
            "--set: key 'seed': expected an integer in [0, 2^64 - 1], found nothing");
  EXPECT_EQ(error_of("seed: 1\n", {"path={pattern: spiral, colour: red}"}),
            "--set: key 'path.colour': unknown key, expected one of pattern, area_mm2, "
            "line_spacing_mm, point_spacing_mm, speed_mm_s, centre_mm, approach_clearance_mm, "
            "region, wound_threshold_mm, wound_grid_mm, wound_smoothing_mm, outline_file, infill, "
            "perimeters, infill_angle_deg, source, gcode_file, gcode_origin_mm, gcode_feed_rate, "
            "travel_clearance_mm, "
            "min_piece_length_mm");
  // a cross-field error caused by --set names --set
  EXPECT_EQ(error_of("path:\n  point_spacing_mm: 0.5\n", {"path.line_spacing_mm=0.4"}),
            "--set: key 'path.line_spacing_mm': expected greater than path.point_spacing_mm (0.5) "
            "for a raster, found 0.4");
}

TEST_F(ScenarioTest, ApplyOverrideForSweeps) {
  Scenario s = load("seed: 1\n");
  apply_override(s, "path.pattern", "spiral", "sweep.yaml:4:7");
  apply_override(s, "controller", "{horizon: 12, k_d: 1.0e5}", "sweep.yaml:5:7");
  apply_override_string(s, "rangefinder.noise_std_mm=0.01");
  validate_scenario(s, "sweep.yaml");
  EXPECT_EQ(s.path.pattern, Pattern::spiral);
  EXPECT_EQ(s.controller.horizon, 12);
  EXPECT_EQ(s.controller.k_d, 1.0e5);
  EXPECT_EQ(s.rangefinder.noise_std_mm, 0.01);
  try {
    apply_override(s, "path.area_mm2", "-3", "sweep.yaml:6:7");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              "sweep.yaml:6:7: key 'path.area_mm2': expected a positive number, found -3");
  }
  apply_override(s, "path.point_spacing_mm", "5", "sweep.yaml:7:7");
  try {
    validate_scenario(s, "sweep.yaml");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              "sweep.yaml: key 'path.point_spacing_mm': expected less than path.line_spacing_mm "
              "(2) for a spiral, found 5");
  }
}

// ----------------------------------------------------- round trip and hash

TEST_F(ScenarioTest, RoundTripKeepsEverySetting) {
  write_file(root() / "meshes/arm.obj", "v 0 0 0\n");
  // a value off the default in every section, awkward numbers included
  const Scenario a = load(
      "name: trip\nseed: 18446744073709551615\n"
      "robot: {base_link: \"base\\\"q\", initial_q: [0.1, -0.2, 0.3, -2, 0, 1.5, 0.7]}\n"
      "skin: {source: mesh, mesh: ../meshes/arm.obj, mesh_scale: 0.001, bumps: 0}\n"
      "calibration: {translation_mm: [0.1, 0.2, 0.30000000000000004], rotation_deg: [0, 0, "
      "1e-9]}\n"
      "path: {pattern: figure_eight, area_mm2: 433.3, speed_mm_s: 0.1}\n"
      "controller: {horizon: 5, k_a: 1.5e-300, integration: previous_command}\n"
      "layer_height: {target_mm: 1.25, gain: 0}\n"
      "rangefinder: {dropout_prob: 0.125, offset_mm: [1, 2, 3]}\n"
      "sim: {timestep_ms: 0.5, friction: false, joint_bandwidth_hz: 7.5}\n");
  const std::string yaml = to_yaml(a);
  const Scenario b = load_scenario_string(yaml, src());
  EXPECT_TRUE(same_settings(a, b)) << yaml;
  EXPECT_EQ(to_yaml(b), yaml);
  EXPECT_EQ(b.calibration.translation_mm[2], 0.30000000000000004);
  EXPECT_EQ(b.robot.base_link, "base\"q");
  EXPECT_EQ(b.seed, 18446744073709551615ull);

  const Scenario d = load("seed: 1\n");
  EXPECT_TRUE(same_settings(load_scenario_string(to_yaml(d), src()), d));
  EXPECT_FALSE(same_settings(a, d));
}

TEST_F(ScenarioTest, DumpIsInSchemaOrder) {
  const std::string yaml = to_yaml(load("seed: 1\n"));
  EXPECT_EQ(yaml.find("# resolved from " + src() + "\nname: \"case\"\nseed: 1\nrobot:\n  urdf: "),
            0u)
      << yaml;
  EXPECT_LT(yaml.find("  area_mm2: 800\n"), yaml.find("  line_spacing_mm: 2\n"));
  EXPECT_LT(yaml.find("\nrangefinder:\n"), yaml.find("\nsim:\n"));
  EXPECT_NE(yaml.find("  initial_q: [0, -0.785398, 0, -2.356194, 0, 1.570796, 0.785398]\n"),
            std::string::npos);
}

TEST_F(ScenarioTest, HashIsStableAndSensitive) {
  const std::string text = "path:\n  pattern: spiral\n";
  const std::string h = scenario_hash(load(text));
  EXPECT_EQ(h.size(), 16u);
  EXPECT_EQ(h.find_first_not_of("0123456789abcdef"), std::string::npos);
  EXPECT_EQ(scenario_hash(load(text)), h);
  // the same content written differently
  EXPECT_EQ(scenario_hash(load("# a comment\npath: {pattern: spiral, area_mm2: 800.0}\n")), h);
  // one key changed
  EXPECT_NE(scenario_hash(load("path:\n  pattern: spiral\n", {"seed=2"})), h);
  EXPECT_NE(scenario_hash(load("path:\n  pattern: spiral\n", {"path.area_mm2=800.5"})), h);

  // the same tree in another folder hashes equally
  const fs::path other = make_tree("b");
  write_file(root() / "scenarios/same.yaml", text);
  write_file(other / "scenarios/same.yaml", text);
  const Scenario x = load_scenario((root() / "scenarios/same.yaml").string());
  const Scenario y = load_scenario((other / "scenarios/same.yaml").string());
  EXPECT_NE(x.robot.urdf, y.robot.urdf);
  EXPECT_EQ(scenario_hash(x), scenario_hash(y));
  fs::remove_all(other);
}

// ------------------------------------------------------------------ paths

TEST_F(ScenarioTest, RelativePathsResolveAgainstTheScenarioFolder) {
  write_file(root() / "robots/arm.urdf", "<robot name='y'/>\n");
  write_file(root() / "scenarios/sub/rel.yaml",
             "robot:\n  urdf: ../../robots/arm.urdf\n"
             "  mjcf: ../../scenes/panda_printhead.xml\n");
  const Scenario s = load_scenario((root() / "scenarios/sub/rel.yaml").string());
  EXPECT_EQ(s.robot.urdf, (root() / "robots/arm.urdf").string());
  EXPECT_EQ(s.robot.mjcf, (root() / "scenes/panda_printhead.xml").string());
  EXPECT_TRUE(fs::path(s.source_file).is_absolute());
  EXPECT_EQ(s.name, "rel");

  // absolute paths stay as they are
  const std::string absolute = (root() / "robots/arm.urdf").string();
  EXPECT_EQ(load("robot:\n  urdf: " + absolute + "\n").robot.urdf, absolute);

  // --set paths are relative to the working directory
  const fs::path cwd = fs::current_path();
  fs::current_path(root() / "robots");
  const Scenario t = load("seed: 1\n", {"robot.urdf=arm.urdf"});
  fs::current_path(cwd);
  EXPECT_EQ(t.robot.urdf, (root() / "robots/arm.urdf").string());
}

TEST_F(ScenarioTest, DefaultNameIsASafeStem) {
  write_file(root() / "scenarios/my run (2).yaml", "seed: 1\n");
  EXPECT_EQ(load_scenario((root() / "scenarios/my run (2).yaml").string()).name, "my_run__2_");
}

// ---------------------------------------------------------------- garbage

// loading either works or throws ScenarioError; nothing else escapes
void expect_no_crash(const std::string& text, const std::string& name) {
  try {
    load_scenario_string(text, name);
  } catch (const ScenarioError&) {
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a ScenarioError: " << e.what();
  }
}

TEST_F(ScenarioTest, GarbageNeverCrashes) {
  const unsigned seed = 20240611;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 rng(seed);
  std::ifstream in(std::string(PPFC_SOURCE_DIR) + "/scenarios/nominal.yaml");
  const std::string nominal((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(nominal.empty());
  const std::string alphabet = " \t\n:-[]{},#'\"&*!|>?%@`.0123456789aez\\";
  for (int i = 0; i < 3000; ++i) {
    std::string text = nominal;
    const int edits = 1 + static_cast<int>(rng() % 8);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % text.size();
      switch (rng() % 4) {
        case 0:
          text[at] = alphabet[rng() % alphabet.size()];
          break;
        case 1:
          text[at] = static_cast<char>(rng() % 256);
          break;
        case 2:
          text.erase(at, rng() % 20);
          break;
        default:
          text.insert(at, std::string(1 + rng() % 5, alphabet[rng() % alphabet.size()]));
      }
      if (text.empty()) text = "x";
    }
    expect_no_crash(text, src());
  }
  for (int i = 0; i < 500; ++i) {
    std::string text(rng() % 200, ' ');
    for (char& c : text) c = static_cast<char>(rng() % 256);
    expect_no_crash(text, src());
  }
  // a node opening with ',' outside [ ] or { }: yaml-cpp 0.7 allocates until
  // memory runs out on these (found by this test's mutations)
  // ("!,", the quoted-scalar cases and the last come from the libFuzzer target,
  // scripts/fuzz.sh; the last has no comma: the loader's allocation budget,
  // parse_budget.hpp, refuses it)
  for (const char* text : {",", ", x", "# c\n, x\n", "- a\n,", "&x ,", "!t ,", "a:\n  b: 1\n,\n",
                           "!,", "&a,", "a: !t,", "#\n \"\" ,\" a\n", "&a !,", "!\t,", "a: b, c\n",
                           "''''&'''''rm, s are relat'''''''''", "'''0\n 'hor\n?\n?\n?\nO\"5t",
                           "''''c\n? ? 1\n'''/&''\n", "''''c\n? ? 1\n'''/&\n'''/&''''''"}) {
    expect_no_crash(text, src());
  }
  // ... while a ',' in a comment or a flow list is fine, and so is the
  // densest valid YAML found (~600 bytes allocated per byte of text) at a
  // size the budget's fixed part alone would not cover
  {
    std::string dense = "{";
    for (int i = 0; i < 50000; ++i) dense += "a,";
    dense += "a}\n";
    EXPECT_TRUE(detail::parse_yaml_document(dense, "dense.yaml").IsMap());
  }
  EXPECT_EQ(load("seed: 3\n# , x\ncalibration: {translation_mm: [1, 2, 3]}\n").seed, 3u);
  // structures yaml-cpp might recurse into or expand
  expect_no_crash("a: &a [*a]\n", src());
  expect_no_crash("path: &p {pattern: spiral}\nsim: *p\n", src());
  expect_no_crash(std::string(1 << 20, 'a'), src());
  expect_no_crash(std::string((1 << 20) + 1, 'a'), src());
  expect_no_crash("name: \"" + std::string(100000, '\\') + "\"\n", src());
  expect_no_crash(std::string(50000, '\n') + "seed: 1\n", src());
}

}  // namespace
}  // namespace ppfc::app
