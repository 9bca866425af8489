// The OpenRocket import through the facade (api/import_openrocket.hpp): every shared design
// file becomes a case that /v1/aero/estimate and the case analyses accept unchanged; what
// cannot be represented is a named warning; the estimate's static margin on the imported
// case agrees with OpenRocket's stored one; bad uploads are 4xx with a pointer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "api/dispatch.hpp"
#include "api/import_openrocket.hpp"
#include "import/openrocket.hpp"
#include "import/rasp.hpp"
#include "tests/support/facade_calls.hpp"
#include "tests/support/shared_data.hpp"

namespace rollres::api {
namespace {

using json = nlohmann::json;
using testing::run_json;
using testing::shared_openrocket_file;

const char* kFiles[] = {"A_simple_model_rocket.ork", "Clustered_motors.ork", "Simulation_scripting.ork",
                        "Three_stage_low_power_rocket.ork", "Tube_fin_rocket.ork", "Two_stage_high_power_rocket.ork"};

json import_file(const std::string& name, const ImportOptions& o = {}, int expected_status = 200) {
  ImportInput in;
  const std::string bytes = shared_openrocket_file(name);
  in.design = bytes;
  in.design_name = name;
  const Reply r = import_openrocket(in, o);
  EXPECT_EQ(r.status, expected_status) << name << ": " << r.body.substr(0, 2000);
  return json::parse(r.body);
}

std::set<std::string> warning_codes(const json& result) {
  std::set<std::string> out;
  for (const auto& w : result.at("warnings")) out.insert(w.at("code").get<std::string>());
  return out;
}

TEST(ImportOpenRocket, EverySharedFileIsACaseTheAnalysesAcceptUnchanged) {
  for (const char* file : kFiles) {
    SCOPED_TRACE(file);
    const json r = import_file(file);
    ASSERT_EQ(r.value("status", ""), "imported");
    const json& c = r.at("case");
    run_json("aero/estimate", c, 200);
    const json motion = run_json("motion", c, 200);
    EXPECT_TRUE(motion.contains("summary")) << motion.dump().substr(0, 400);
    run_json("resonance", c, 200);
    // The result says what the user must still add, and why.
    std::set<std::string> pointers;
    for (const auto& t : r.at("to_complete")) {
      pointers.insert(t.at("pointer").get<std::string>());
      EXPECT_GT(t.at("why").get<std::string>().size(), 40u);
    }
    EXPECT_TRUE(pointers.count("/asymmetries"));
    EXPECT_TRUE(pointers.count("/vehicle/structure"));
    EXPECT_EQ(r.at("provenance").at("analysis"), "import/openrocket");
  }
}

// A_simple_model_rocket's XML with a pod set beside its fins.
std::string importer_xml_with_pod() {
  std::string xml = importer::ork_xml(shared_openrocket_file("A_simple_model_rocket.ork"));
  const std::size_t at = xml.find("<trapezoidfinset>");
  EXPECT_NE(at, std::string::npos);
  xml.insert(at, "<podset><name>Side pod</name><subcomponents></subcomponents></podset>");
  return xml;
}

TEST(ImportOpenRocket, UnrepresentablePartsAreNamedWarnings) {
  EXPECT_TRUE(warning_codes(import_file("Tube_fin_rocket.ork")).count("tube_fins"));
  EXPECT_TRUE(warning_codes(import_file("Clustered_motors.ork")).count("cluster"));
  EXPECT_TRUE(warning_codes(import_file("Three_stage_low_power_rocket.ork")).count("freeform_fins"));
  // No shared file has a pod: one added to a real design's XML (the importer takes the XML too).
  std::string xml = importer_xml_with_pod();
  ImportInput in;
  in.design = xml;
  const Reply r = import_openrocket(in, {});
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 1000);
  EXPECT_TRUE(warning_codes(json::parse(r.body)).count("pod"));
}

}  // namespace
}  // namespace rollres::api

namespace rollres::api {
namespace {

// The static margin of /v1/aero/estimate on the imported case, with OpenRocket's c.g., against
// OpenRocket's stored margin at its alpha -> 0 points (alpha < 1e-3 rad, Mach <= 0.7) of the
// two designs whose every part is represented. Bound, stated from issue 22's linear-limit
// agreement (x_cp within 3 mm) and the file's rounding (c.g. to 1 mm, margin to 1e-3):
// (3 mm + 0.5 mm) / d + 0.0005 calibers.
TEST(ImportOpenRocket, StaticMarginAgreesWithOpenRocketsOwn) {
  for (const char* file : {"A_simple_model_rocket.ork", "Two_stage_high_power_rocket.ork"}) {
    SCOPED_TRACE(file);
    const json r = import_file(file);
    const json& o = r.at("openrocket");
    const double d = r.at("case").at("vehicle").at("reference_diameter_m").get<double>();
    std::vector<std::size_t> points;
    std::set<double> machs;
    for (std::size_t i = 0; i < o.at("time_s").size(); ++i) {
      const json& a = o["angle_of_attack_rad"][i];
      const json& m = o["stability_margin_calibers"][i];
      if (a.is_null() || m.is_null() || !(a.get<double>() > 0 && a.get<double>() < 1e-3)) continue;
      if (o["mach"][i].get<double>() > 0.7) continue;
      points.push_back(i);
      machs.insert(o["mach"][i].get<double>());
    }
    ASSERT_GE(points.size(), 3u);
    ASSERT_LE(machs.size(), 200u);
    json request = r.at("case");
    request["options"] = {{"mach", std::vector<double>(machs.begin(), machs.end())}};
    const json e = run_json("aero/estimate", request, 200);
    std::map<double, double> x_cp;
    for (const auto& row : e.at("estimates")) x_cp[row.at("mach").get<double>()] = row.at("x_cp_m").get<double>();
    double worst = 0;
    for (std::size_t i : points) {
      const double ours = (x_cp.at(o["mach"][i].get<double>()) - o["cg_x_m"][i].get<double>()) / d;
      worst = std::max(worst, std::fabs(ours - o["stability_margin_calibers"][i].get<double>()));
    }
    const double bound = 0.0035 / d + 0.0005;
    std::printf("%s: %zu points at alpha -> 0, worst static margin difference %.4f calibers (bound %.4f)\n", file,
                points.size(), worst, bound);
    EXPECT_LT(worst, bound);
  }
}

TEST(ImportOpenRocket, EachFlightPhaseOfAMultiStageDesignIsACase) {
  for (long attached : {1L, 2L}) {
    SCOPED_TRACE(attached);
    ImportOptions o;
    o.stages_attached = attached;
    const json r = import_file("Two_stage_high_power_rocket.ork", o);
    EXPECT_EQ(r.at("flight").at("stages_attached"), attached);
    const json& g = r.at("case").at("vehicle").at("geometry");
    const auto& stages = r.at("design").at("stages");
    EXPECT_NEAR(g.at("length_m").get<double>(), stages[attached - 1].at("x_aft_m").get<double>(), 1e-12);
    EXPECT_EQ(r.at("flight").at("start_event"), attached == 2 ? "launchrod" : "stageseparation");
    run_json("motion", r.at("case"), 200);
  }
}

TEST(ImportOpenRocket, BadUploadsAndOptionsAre4xxWithAPointer) {
  auto problem = [](std::string_view design, const ImportOptions& o) {
    ImportInput in;
    in.design = design;
    const Reply r = import_openrocket(in, o);
    EXPECT_GE(r.status, 400);
    EXPECT_LT(r.status, 500);
    EXPECT_EQ(r.content_type, "application/problem+json");
    return json::parse(r.body);
  };
  EXPECT_TRUE(testing::has_pointer(problem("not a design", {}), "/design"));
  EXPECT_TRUE(testing::has_pointer(problem("", {}), "/design"));
  const std::string ork = shared_openrocket_file("A_simple_model_rocket.ork");
  ImportOptions o;
  o.simulation = "no such simulation";
  EXPECT_TRUE(testing::has_pointer(problem(ork, o), "/options/simulation"));
  o = {};
  o.trajectory = "sideways";
  EXPECT_TRUE(testing::has_pointer(problem(ork, o), "/options/trajectory"));
  o = {};
  o.stages_attached = 2;
  EXPECT_TRUE(testing::has_pointer(problem(ork, o), "/options/stages_attached"));
  o = {};
  o.roll_model = "magic";
  EXPECT_TRUE(testing::has_pointer(problem(ork, o), "/options/roll_model"));
  // A truncated archive: the zip's central directory is gone.
  EXPECT_TRUE(testing::has_pointer(problem(std::string_view(ork).substr(0, ork.size() / 2), {}), "/design"));
}


// Found by fuzz_import: a nose 3.3e77 m long passed core::validate (finite and positive),
// and the generated trajectory's tables turned non-finite: a 500. The imported geometry now
// passes vehicle.geometry's own bounds (a part's dimension is at most 1 km).
TEST(ImportOpenRocket, APartBeyondThePhysicalBoundsIsA422NamingIt) {
  std::string xml = importer::ork_xml(shared_openrocket_file("A_simple_model_rocket.ork"));
  const std::size_t nose = xml.find("<nosecone>");
  ASSERT_NE(nose, std::string::npos);
  const std::size_t from = xml.find("<length>", nose), to = xml.find("</length>", nose);
  ASSERT_LT(from, to);
  xml.replace(from + 8, to - from - 8, "3.3e77");
  for (const char* trajectory : {"flight_data", "generate"}) {
    ImportInput in;
    in.design = xml;
    in.motor = shared_openrocket_file("Klima_C6.eng");
    ImportOptions o;
    o.trajectory = trajectory;
    const Reply r = import_openrocket(in, o);
    ASSERT_EQ(r.status, 422) << trajectory << ": " << r.body.substr(0, 1000);
    const json p = json::parse(r.body);
    EXPECT_TRUE(testing::has_pointer(p, "/design")) << p.dump();
    EXPECT_NE(p.dump().find("/geometry/nose/length_m"), std::string::npos) << p.dump();
  }
}

// Found by fuzz_import: a design whose XML holds a byte that is not UTF-8 reached the JSON
// writer and was a 500. The text of a real design, with its rocket's name damaged two ways.
TEST(ImportOpenRocket, TextThatIsNotUnicodeIsA422AtTheDesign) {
  const std::string xml = importer::ork_xml(shared_openrocket_file("A_simple_model_rocket.ork"));
  const std::size_t name = xml.find("<name>", xml.find("<rocket>"));
  ASSERT_NE(name, std::string::npos);
  const std::size_t at = name + 6;
  auto problem_of = [](const std::string& design) {
    ImportInput in;
    in.design = design;
    const Reply r = import_openrocket(in, {});
    EXPECT_EQ(r.status, 422) << r.body.substr(0, 400);
    return json::parse(r.body);
  };
  std::string raw = xml;
  raw.insert(at, "\x95");  // a lone continuation byte (Windows-1252's bullet)
  const json p = problem_of(raw);
  EXPECT_TRUE(testing::has_pointer(p, "/design"));
  EXPECT_NE(p.value("detail", "").find("byte " + std::to_string(at) + " of the design's XML is not valid UTF-8"),
            std::string::npos) << p.dump();
  std::string reference = xml;
  reference.insert(at, "&#xD800;");  // valid UTF-8 text naming a surrogate, which is no character
  EXPECT_TRUE(testing::has_pointer(problem_of(reference), "/design"));
  // The undamaged text imports: the refusals above are about the damage alone.
  ImportInput in;
  in.design = xml;
  EXPECT_EQ(import_openrocket(in, {}).status, 200);
}

}  // namespace
}  // namespace rollres::api

namespace rollres::api {
namespace {

// The motor as OpenRocket flew it in a simulation: its thrust column from ignition to
// burnout and its motor masses, written as a RASP file (the motor dimensions of the design's
// mount).
std::string motor_as_flown(const importer::Simulation& s, const importer::Motor& dims) {
  const importer::FlightBranch& b = s.branches.front();
  const auto& t = *b.column("Time");
  const auto& f = *b.column("Thrust");
  const auto& m = *b.column("Motor mass");
  const double burnout = b.events.at("burnout").front();
  importer::RaspMotor motor;
  motor.designation = dims.designation.empty() ? "M" : "flown";
  motor.manufacturer = "OpenRocket";
  motor.diameter_m = dims.diameter_m;
  motor.length_m = dims.length_m;
  std::size_t last = 0;
  for (std::size_t i = 0; i < t.size() && t[i] <= burnout; ++i) {
    if (!motor.time_s.empty() && !(t[i] > motor.time_s.back())) continue;
    motor.time_s.push_back(t[i]);
    motor.thrust_n.push_back(f[i]);
    last = i;
  }
  if (motor.thrust_n.back() != 0.0) motor.time_s.push_back(motor.time_s.back() + 1e-3), motor.thrust_n.push_back(0.0);
  motor.total_kg = m.front();
  motor.propellant_kg = m.front() - m[last];
  return importer::write_rasp(motor);
}

// The generated trajectory of an imported design flown with OpenRocket's own motor, against
// OpenRocket's simulation of it (its apogee had the recovery not deployed early, and the
// burnout velocity). Bounds stated before the comparison, from the models' differences:
// the drag estimate against OpenRocket's (within 10% in coast, OpenRocketAgainstEstimate),
// the mass model (3%), a point mass in a zero-lift gravity turn against OpenRocket's 6-DOF
// flight weathercocking into 2 m/s of wind, the motor masses stored to 1 g. For a model
// rocket the burnout velocity moves about 1:1 with the mass and 0.15:1 with the drag, the
// coast height 0.4:1 with the drag and 1.1:1 with the burnout velocity: burnout velocity
// within 5%, apogee within 10%.
TEST(ImportOpenRocket, GeneratedFlightAgainstOpenRocketsSimulation) {
  const std::pair<const char*, const char*> flights[] = {{"A_simple_model_rocket.ork", "Simulation 1"},
                                                         {"A_simple_model_rocket.ork", "Simulation 2"},
                                                         {"A_simple_model_rocket.ork", "Simulation 5"},
                                                         {"Simulation_scripting.ork", "No controlling"}};
  for (const auto& [file, simulation] : flights) {
    SCOPED_TRACE(std::string(file) + " " + simulation);
    const std::string ork = shared_openrocket_file(file);
    const importer::Design d = importer::read_ork(ork);
    const importer::Simulation* s = nullptr;
    for (const auto& x : d.simulations)
      if (x.name == simulation) s = &x;
    ASSERT_NE(s, nullptr);
    ASSERT_FALSE(d.motors.empty());
    const std::string eng = motor_as_flown(*s, d.motors.front());
    ImportInput in;
    in.design = ork;
    in.motor = eng;
    ImportOptions o;
    o.trajectory = "generate";
    o.simulation = simulation;
    const Reply r = import_openrocket(in, o);
    ASSERT_EQ(r.status, 200) << r.body.substr(0, 1000);
    const json result = json::parse(r.body);
    const json& f = result.at("flight");
    const double apogee = f.at("apogee_m").get<double>(), v_bo = f.at("burnout_velocity_m_s").get<double>();
    const double or_apogee = f.at("openrocket").at("apogee_m").get<double>();
    const double or_v_bo = f.at("openrocket").at("burnout_velocity_m_s").get<double>();
    std::printf("%s, %s: apogee %.1f m (OpenRocket %.1f, %+.1f%%), burnout velocity %.1f m/s (%.1f, %+.1f%%)\n", file, simulation,
                apogee, or_apogee, 100 * (apogee / or_apogee - 1), v_bo, or_v_bo, 100 * (v_bo / or_v_bo - 1));
    EXPECT_NEAR(apogee / or_apogee, 1.0, 0.10);
    EXPECT_NEAR(v_bo / or_v_bo, 1.0, 0.05);
    // The generated case runs the analyses as it is.
    run_json("trajectory", result.at("case"), 200);
    run_json("motion", result.at("case"), 200);
  }
}

}  // namespace
}  // namespace rollres::api

namespace rollres::api {
namespace {

// A design without flight data (its simulations removed from the XML) and a motor: the
// trajectory is generated; without a motor it is a 422 naming the design; a bad motor file is a
// 422 naming the motor; a multi-stage design flies one stage at a time.
TEST(ImportOpenRocket, WithoutFlightDataTheMotorGeneratesTheTrajectory) {
  std::string xml = importer::ork_xml(shared_openrocket_file("A_simple_model_rocket.ork"));
  const std::size_t a = xml.find("<simulations>"), b = xml.find("</simulations>");
  ASSERT_NE(a, std::string::npos);
  xml.erase(a, b + std::string("</simulations>").size() - a);
  const std::string eng = shared_openrocket_file("Klima_C6.eng");
  ImportInput in;
  in.design = xml;
  in.motor = eng;
  const Reply r = import_openrocket(in, {});
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 1000);
  const json result = json::parse(r.body);
  EXPECT_EQ(result.at("flight").at("trajectory"), "generated");
  EXPECT_FALSE(result.at("flight").contains("openrocket"));
  EXPECT_TRUE(result.at("case").at("trajectory").contains("generate"));
  EXPECT_GT(result.at("flight").at("apogee_m").get<double>(), 100.0);
  run_json("resonance", result.at("case"), 200);

  auto problem_at = [](const ImportInput& input, const ImportOptions& o, const std::string& pointer) {
    const Reply p = import_openrocket(input, o);
    EXPECT_EQ(p.status, 422) << p.body.substr(0, 500);
    EXPECT_TRUE(testing::has_pointer(json::parse(p.body), pointer)) << p.body.substr(0, 500);
  };
  ImportInput no_motor = in;
  no_motor.motor = {};
  problem_at(no_motor, {}, "/design");
  ImportInput bad_motor = in;
  bad_motor.motor = "C6 18 70 P 0.0096 0.0205 Klima\n0.5 3\n0.2 1\n";
  problem_at(bad_motor, {}, "/motor");
  ImportInput weak = in;  // 1 mN for a second does not lift 50 g
  weak.motor = "W1 18 70 P 0.001 0.002 Test\n0.5 0.001\n1.0 0\n";
  problem_at(weak, {}, "/motor");
  ImportInput two = in;
  const std::string two_stage = shared_openrocket_file("Two_stage_high_power_rocket.ork");
  two.design = two_stage;
  ImportOptions generate;
  generate.trajectory = "generate";
  problem_at(two, generate, "/options/stages_attached");
  generate.stages_attached = 1;
  two.motor = "H100 38 150 P 0.1 0.2 Test\n0.01 100\n1.5 100\n1.6 0\n";  // the 1.1 kg sustainer needs more than a C6
  const Reply sustainer = import_openrocket(two, generate);
  EXPECT_EQ(sustainer.status, 200) << sustainer.body.substr(0, 500);
}

// The motor's designation and maker reach the result's text, as the design's names do: a motor
// file that is not UTF-8 is a 422 naming /motor and the byte (it was the JSON writer's
// type_error, reported at /design). A file name that is not UTF-8 is the upload's label only:
// the import goes on and the provenance quotes it with '?' for the bad byte.
TEST(ImportOpenRocket, AMotorFileThatIsNotUnicodeIsA422AtTheMotor) {
  std::string xml = importer::ork_xml(shared_openrocket_file("A_simple_model_rocket.ork"));
  const std::size_t a = xml.find("<simulations>"), b = xml.find("</simulations>");
  ASSERT_NE(a, std::string::npos);
  xml.erase(a, b + std::string("</simulations>").size() - a);
  std::string eng = shared_openrocket_file("Klima_C6.eng");
  const std::size_t header = eng.find("\nC6 ");  // the line after the comments
  ASSERT_NE(header, std::string::npos);
  const std::size_t at = eng.find("Klima", header);
  ASSERT_NE(at, std::string::npos);
  std::string damaged = eng;
  damaged.insert(at, "\x95");  // Windows-1252's bullet in the maker's name
  ImportInput in;
  in.design = xml;
  in.motor = damaged;
  const Reply r = import_openrocket(in, {});
  ASSERT_EQ(r.status, 422) << r.body.substr(0, 500);
  const json p = json::parse(r.body);
  EXPECT_TRUE(testing::has_pointer(p, "/motor")) << p.dump();
  EXPECT_NE(p.value("detail", "").find("byte " + std::to_string(at) + " of the motor file is not valid UTF-8"), std::string::npos)
      << p.dump();
  in.motor = eng;
  in.design_name = "fus\xe9" "e.ork";  // Latin-1
  const Reply named = import_openrocket(in, {});
  ASSERT_EQ(named.status, 200) << named.body.substr(0, 500);
  EXPECT_EQ(json::parse(named.body).at("provenance").at("design_file"), "fus?e.ork");
}

}  // namespace
}  // namespace rollres::api
