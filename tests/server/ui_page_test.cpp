// The web page at /ui in headless Chromium, against a real `rollres serve` on a free port, in
// every state a user meets: empty, an example loaded (the form, its tables), a run (charts, figures,
// downloads, an overlay of a second run), a job with progress, an error shown at its field, a
// cancelled job, a narrow window, and a server that asks for a bearer token. Each state's
// screenshot is kept in artifacts/ui_*.png and the page's elements are checked for presence
// (not pixels). If Chromium cannot run, these tests FAIL (they never skip).
#include <gtest/gtest.h>
#include <httplib.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/xml_summary.hpp"

namespace {

using json = nlohmann::json;

// `rollres serve --port 0 --port-file F --data-dir D` in a directory of its own, stopped with
// SIGTERM at the end; with a token, the server runs with --auth-token-file holding it.
class Server {
 public:
  explicit Server(const std::string& token = "") {
    char dir[] = "/tmp/rollres_ui_test_XXXXXX";
    if (!mkdtemp(dir)) throw std::runtime_error("mkdtemp failed");
    dir_ = dir;
    const std::string port_file = dir_ + "/port", data = dir_ + "/data", log = dir_ + "/server.log";
    std::vector<std::string> args = {ROLLRES_BINARY, "serve", "--host", "127.0.0.1", "--port", "0", "--port-file",
                                     port_file, "--data-dir", data, "--workers", "1"};
    if (!token.empty()) {
      std::ofstream(dir_ + "/tokens") << "# the page's test\n" << token << "\n";
      args.insert(args.end(), {"--auth-token-file", dir_ + "/tokens"});
    }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_ = fork();
    if (pid_ == 0) {
      FILE* f = std::freopen(log.c_str(), "w", stderr);
      (void)f;
      execv(ROLLRES_BINARY, argv.data());
      _exit(127);
    }
    for (int i = 0; i < 300 && port_ == 0; ++i) {
      std::ifstream in(port_file);
      int p = 0;
      if (in >> p && p > 0) port_ = p;
      else std::this_thread::sleep_for(std::chrono::milliseconds(50));
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        throw std::runtime_error("rollres serve exited early; see " + dir_ + "/server.log");
      }
    }
    if (port_ == 0) throw std::runtime_error("rollres serve wrote no port file within 15 s");
  }
  ~Server() {
    stop();
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  void stop() {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    int status = 0;
    for (int i = 0; i < 100; ++i) {
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    kill(pid_, SIGKILL);
    waitpid(pid_, &status, 0);
    pid_ = -1;
  }
  int port() const { return port_; }
  std::string url(const std::string& path) const { return "http://127.0.0.1:" + std::to_string(port_) + path; }
  const std::string& dir() const { return dir_; }  // this test's own: /tmp is shared by every test process

 private:
  std::string dir_;
  pid_t pid_ = -1;
  int port_ = 0;
};

TEST(UiPage, IsOneSelfContainedHtmlDocument) {
  Server server;
  httplib::Client cli("127.0.0.1", server.port());
  const auto r = cli.Get("/ui");
  ASSERT_TRUE(r) << "no answer from /ui";
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Content-Type").rfind("text/html", 0), 0u) << r->get_header_value("Content-Type");
  const std::string& page = r->body;
  EXPECT_EQ(page.rfind("<!doctype html>", 0), 0u);
  // Works offline: nothing is loaded from elsewhere (the vendored uPlot is inline; its banner
  // comment names its home page, which is text, not a request).
  for (const char* external : {"<link", "src=", "@import", "url(http", "fetch(\"http", "fetch('http"})
    EXPECT_EQ(page.find(external), std::string::npos) << external;
  // The registry's analyses are all offered.
  for (const char* a : {"\"motion\"", "\"resonance\"", "\"cg-tolerance\"", "\"contours\"", "\"checks\"", "\"envelope\""})
    EXPECT_NE(page.find(a), std::string::npos) << a;
  // uPlot is vendored with its licence; the form description came from openapi.yaml.
  EXPECT_NE(page.find("uPlot"), std::string::npos);
  EXPECT_NE(page.find("The MIT License"), std::string::npos);
  EXPECT_NE(page.find("\"reference_diameter_m\":{\"type\":\"number\",\"minimum\":0.001,\"maximum\":100}"), std::string::npos);
}

// Runs ui_browser.py on /ui<hash> with its extra arguments; the screenshot is
// artifacts/ui_<name>.png. Fails the test (never skips) when Chromium cannot drive the page.
json browse(const Server& server, const std::string& hash, const std::string& name, const std::string& extra = {}) {
  const std::string artifacts = std::string(ROLLRES_SOURCE_DIR) + "/artifacts";
  const std::string shot = artifacts + "/ui_" + name + ".png";
  std::remove(shot.c_str());
  int status = 0;
  const std::string err_path = server.dir() + "/ui_browser_" + name + ".err";
  const std::string cmd = std::string("/usr/bin/python3 ") + ROLLRES_SOURCE_DIR + "/tests/support/ui_browser.py '" +
                          server.url("/ui" + hash) + "' '" + shot + "' 150 " + extra;
  const std::string out = rollres::testing::run_command(cmd + " 2>'" + err_path + "'", &status);
  std::ifstream errf(err_path);
  const std::string err((std::istreambuf_iterator<char>(errf)), {});
  EXPECT_EQ(status, 0) << "headless Chromium could not drive the page (this is a failure, not a skip):\n" << err;
  if (status != 0) return json();
  const json s = json::parse(out);
  std::cout << "[ page " << name << " ] " << s.dump().substr(0, 900) << "\n";
  EXPECT_FALSE(s["timed_out"]) << name << ": the page did not reach its state: " << s["status"] << " " << s["summary"];
  EXPECT_TRUE(s["exceptions"].empty()) << name << ": " << s["exceptions"].dump();
  std::ifstream png(shot, std::ios::binary);
  char sig[8] = {};
  png.read(sig, 8);
  EXPECT_EQ(std::string(sig, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << "no screenshot at " << shot;
  return s;
}

// A shell-quoted step for ui_browser.py: wait until `cond`, then run `action`.
std::string step(const std::string& cond, const std::string& action) { return "--step '" + cond + ";;" + action + "' "; }
std::string final_state(const std::string& cond) { return "--final '" + cond + "' "; }

// A job run from the page finished, and its first chart's title holds `title_part` with
// `series` series (`series_are` names them), beside the SVG figure.
void expect_job_drew_chart(const json& s, const std::string& title_part, int series, const std::string& series_are) {
  ASSERT_FALSE(s.is_null());
  ASSERT_EQ(s["state"], "done") << "status line: " << s["status"] << "\nsummary: " << s["summary"];
  EXPECT_TRUE(s["job_url"].is_string());
  ASSERT_FALSE(s["charts"].empty()) << s["charts"].dump();
  EXPECT_NE(s["charts"][0]["title"].get<std::string>().find(title_part), std::string::npos) << s["charts"].dump();
  EXPECT_EQ(s["charts"][0]["series"], series) << series_are;
  ASSERT_FALSE(s["plots"].empty()) << "the SVG figure";
}
const std::string kReady = "document.body.dataset.state === \"ready\"";

// A contour sweep with the motion verification: a job of 10 shards that takes seconds.
std::string slow_contours_request() {
  json c = json::parse(std::ifstream(std::string(ROLLRES_SOURCE_DIR) + "/examples/aerobee150.json"));
  c["options"] = {{"sweep", {{"parameter", "c_m0"}, {"values", {0.0, 2e-4, 4e-4, 6e-4, 8e-4, 1e-3, 1.2e-3, 1.4e-3, 1.6e-3, 1.8e-3}}}},
                  {"verify", {{"enabled", true}, {"output_interval_s", 0.5}}}};
  return c.dump();
}
// The JS that puts a request in the JSON view and runs `analysis` (single quotes kept out: the
// step is shell-quoted with them).
std::string run_request_js(const std::string& analysis, const std::string& body) {
  std::string literal = json(body).dump();
  std::string escaped;
  for (char c : literal) escaped += c == '\'' ? std::string("\\u0027") : std::string(1, c);
  return "showTab(\"json\"); document.getElementById(\"case\").value = " + escaped +
         "; document.getElementById(\"analysis\").value = \"" + analysis +
         "\"; describeAnalysis(); document.getElementById(\"run\").click(); true";
}

TEST(UiPage, EmptyShowsTheFormWithNothingToDownload) {
  Server server;
  const json s = browse(server, "#example=none", "empty", final_state(kReady));
  ASSERT_FALSE(s.is_null());
  EXPECT_TRUE(s["form_visible"]);
  EXPECT_EQ(s["form_groups"], json({"units", "vehicle", "asymmetries", "trajectory", "options"}));
  EXPECT_GT(s["form_fields"].get<int>(), 20);
  EXPECT_EQ(s["case_length"], 0);
  EXPECT_TRUE(s["downloads_enabled"].empty());
  EXPECT_TRUE(s["charts"].empty());
  EXPECT_EQ(s["svg_count"], 0);
}

TEST(UiPage, AnExampleLoadedFillsTheFormWithUnitsAndBounds) {
  Server server;
  const json s = browse(server, "#example=aerobee150", "example", final_state(kReady));
  ASSERT_FALSE(s.is_null());
  EXPECT_EQ(s["example"], "aerobee150");
  EXPECT_GT(s["case_length"].get<int>(), 100);
  EXPECT_GT(s["form_fields"].get<int>(), 50);
  for (const char* unit : {"(m)", "(deg)", "(kg·m²)", "(1/rad)"})
    EXPECT_NE(s["form_units"].dump().find(unit), std::string::npos) << unit << " in " << s["form_units"];
  // The form is the chosen analysis's request: motion's own options are fields.
  const std::string pointers = s["form_pointers"].dump();
  for (const char* p : {"\"/options/t_end_s\"", "\"/options/alpha_t_limit_deg\"", "\"/vehicle/reference_diameter_m\""})
    EXPECT_NE(pointers.find(p), std::string::npos) << p << " in " << pointers;
  EXPECT_EQ(s["form_system"], "si");
  // A coefficient's name is no unit: c_n is "c n", not a force "c (N)", nor c_m a length.
  const std::string labels = s["form_labels"].dump();
  EXPECT_NE(labels.find("\"c n\""), std::string::npos) << labels;
  EXPECT_EQ(labels.find("\"c (N)\""), std::string::npos) << labels;
  EXPECT_EQ(labels.find("\"c (m)\""), std::string::npos) << labels;
}

// Another analysis shows its own options; a case switched to US customary units ("units":
// "us" in the form) shows the US names and units.
TEST(UiPage, TheFormFollowsTheAnalysisAndTheUnitSystem) {
  Server server;
  const std::string to_us =
      "document.getElementById(\"analysis\").value = \"contours\"; describeAnalysis(); "
      "window.name = JSON.stringify(Array.from(document.querySelectorAll(\"#form .field\")).map(f => f.dataset.pointer)); "
      "var f = document.querySelector(\"[data-pointer=\\\"/units\\\"] select\"); f.value = JSON.stringify(\"us\"); "
      "f.dispatchEvent(new Event(\"change\")); window.__png = 1; true";
  const json s = browse(server, "#example=none", "form_us", step(kReady, to_us) + final_state("window.__png === 1"));
  ASSERT_FALSE(s.is_null());
  const std::string contours = s["window_name"].get<std::string>();
  EXPECT_NE(contours.find("\"/options/sweep/parameter\""), std::string::npos) << contours;
  EXPECT_EQ(contours.find("\"/options/t_end_s\""), std::string::npos) << "motion's options on the contours form";
  EXPECT_EQ(s["form_system"], "us");
  const std::string pointers = s["form_pointers"].dump();
  EXPECT_NE(pointers.find("\"/vehicle/reference_diameter_in\""), std::string::npos) << pointers;
  EXPECT_EQ(pointers.find("\"/vehicle/reference_diameter_m\""), std::string::npos) << pointers;
  EXPECT_NE(s["form_units"].dump().find("(in)"), std::string::npos) << s["form_units"];
  ASSERT_FALSE(s["form_hints"].empty());
  for (const auto& h : s["form_hints"])  // converted bounds (1 m = 39.37007874 in) to 4 significant digits
    EXPECT_FALSE(std::regex_search(h.get<std::string>(), std::regex("[1-9](\\.?[0-9]){3}\\.?[0-9]*[1-9]"))) << h;
}

// The summary's table at `pointer` (null when the form has none).
json table_at(const json& s, const std::string& pointer) {
  for (const auto& t : s["tables"])
    if (t["pointer"] == pointer) return t;
  return json();
}
bool has(const json& list, const std::string& v) { return std::find(list.begin(), list.end(), json(v)) != list.end(); }
// JS that clicks the button labelled `label` in the controls of the table at `pointer`.
std::string click_table_button(const std::string& pointer, const std::string& label) {
  return "Array.from(document.querySelectorAll(\"[data-pointer=\\\"" + pointer + "#table\\\"] .table-controls button\"))"
         ".find(b => b.textContent === \"" + label + "\").click(); ";
}
const std::string kCase = "JSON.parse(document.getElementById(\"case\").value)";
// JS that puts case `c` into the JSON view (its apostrophes escaped for the page's script) and
// shows the form.
std::string load_case_js(const json& c) {
  std::string literal;
  for (char ch : json(c.dump()).dump()) literal += ch == '\'' ? std::string("\\u0027") : std::string(1, ch);
  return "showTab(\"json\"); document.getElementById(\"case\").value = " + literal + "; showTab(\"form\"); true";
}
// JS that picks alternative `index` in the form's choice labelled `label` ("trajectory: which form").
std::string choose_alternative_js(const std::string& label, int index) {
  return "var s = Array.from(document.querySelectorAll(\"#form .alternatives > select\")).filter(function (x) { "
         "return x.getAttribute(\"aria-label\") === \"" + label + "\"; })[0]; s.value = \"" + std::to_string(index) +
         "\"; s.dispatchEvent(new Event(\"change\")); ";
}

// Tables in the form: the aero columns against Mach, the mass blocks and the stages as rows
// (a stage's loaded/burnt_out members as columns); a row added and deleted again changes every
// column of the JSON; a cell edited is in the JSON, and the server's 422 for it is shown at it.
TEST(UiPage, TheFormEditsTablesAndShowsAnErrorAtItsCell) {
  Server server;
  const std::string add = click_table_button("/vehicle/aero", "+ row") +
                          "window.__probe = {added: " + kCase + ".vehicle.aero.c_lp.length}; true";
  const std::string del =
      "var aeroRows = document.querySelectorAll(\"[data-pointer=\\\"/vehicle/aero#table\\\"] tbody tr\"); "
      "aeroRows[aeroRows.length - 1].querySelector(\"button\").click(); "
      "window.__probe.deleted = " + kCase + ".vehicle.aero.mach.length; true";
  const std::string edit =
      "var c = document.querySelector(\"td[data-pointer=\\\"/trajectory/generate/stages/0/thrust_n\\\"] input\"); "
      "c.value = \"-5\"; c.dispatchEvent(new Event(\"change\")); "
      "window.__probe.thrust = " + kCase + ".trajectory.generate.stages[0].thrust_n; "
      "document.getElementById(\"async\").checked = false; document.getElementById(\"run\").click(); true";
  const std::string tables_drawn = kReady + " && !!document.querySelector(\"[data-pointer=\\\"/vehicle/aero#table\\\"]\")";
  const json s = browse(server, "#example=aerobee150&analysis=motion", "form_tables",
                        step(tables_drawn, add) + step("true", del) + step("true", edit) +
                            final_state("document.body.dataset.state === \"error\""));
  ASSERT_FALSE(s.is_null());
  const json aero = table_at(s, "/vehicle/aero"), blocks = table_at(s, "/vehicle/structure/blocks"),
             stages = table_at(s, "/trajectory/generate/stages");
  ASSERT_FALSE(aero.is_null() || blocks.is_null() || stages.is_null()) << s["tables"].dump();
  EXPECT_EQ(aero["rows"], 14);  // the example's 14 Mach numbers, in every column
  EXPECT_EQ(aero["shown"], 14);
  for (const char* c : {"mach", "c n alpha (1/rad)", "x cp (m)", "c l delta (1/rad)"}) EXPECT_TRUE(has(aero["columns"], c)) << c << aero;
  EXPECT_EQ(blocks["rows"], 13);
  EXPECT_TRUE(has(blocks["columns"], "mass (kg)")) << blocks;
  EXPECT_TRUE(has(blocks["columns"], "pitch inertia (kg·m²)")) << blocks;
  EXPECT_EQ(stages["rows"], 2);
  EXPECT_TRUE(has(stages["columns"], "loaded mass (kg)")) << stages;
  EXPECT_TRUE(has(stages["columns"], "burnt out x cg (m)")) << stages;
  EXPECT_NE(stages["note"].get<std::string>().find("thrust"), std::string::npos) << stages;  // the thrust table: JSON view
  // vehicle.aero: the example's tables (or an estimate from geometry); then the trajectory.
  ASSERT_EQ(s["alternatives"].size(), 2u) << s["alternatives"];
  EXPECT_EQ(s["alternatives"][0]["chosen"], "AeroTables");
  EXPECT_EQ(s["alternatives"][1]["chosen"], "TrajectoryGenerated");
  EXPECT_EQ(s["probe"]["added"], 15);
  EXPECT_EQ(s["probe"]["deleted"], 14);
  EXPECT_EQ(s["probe"]["thrust"], -5);
  EXPECT_EQ(s["state"], "error");
  ASSERT_EQ(s["field_errors"].size(), 1u) << s["field_errors"].dump();
  EXPECT_EQ(s["field_errors"][0]["pointer"], "/trajectory/generate/stages/0/thrust_n");
  EXPECT_NE(s["field_errors"][0]["text"].get<std::string>().find("must be > 0"), std::string::npos) << s["field_errors"];
  EXPECT_LE(s["scroll_width"].get<int>(), s["inner_width"].get<int>() + 1) << "the tables widen the page";
}

// A trajectory given as a table: the form recognises the alternative, pages its 60 rows, adds
// an absent column (mach) to the JSON at the table's length, and switching to the other
// alternative and back restores the table.
TEST(UiPage, ALongTableIsPagedAndAnAlternativeSwitchedBackIsRestored) {
  Server server;
  json c = json::parse(std::ifstream(std::string(ROLLRES_SOURCE_DIR) + "/examples/aerobee150.json"));
  json t = {{"time_s", json::array()}, {"velocity_m_s", json::array()}, {"altitude_m", json::array()}};
  for (int i = 0; i < 60; ++i) {
    t["time_s"].push_back(0.5 * i);
    t["velocity_m_s"].push_back(50.0 + 10.0 * i);
    t["altitude_m"].push_back(100.0 * i);
  }
  c["trajectory"] = t;
  const std::string load = load_case_js(c);
  const std::string turn = click_table_button("/trajectory", "▶") + click_table_button("/trajectory", "+ mach") +
                           "window.__probe = {mach: " + kCase + ".trajectory.mach.length}; true";
  // The trajectory's choice (vehicle.aero's comes first).
  const std::string away = choose_alternative_js("trajectory: which form", 1) + "window.__probe.away = " + kCase + ".trajectory; true";
  const std::string back = choose_alternative_js("trajectory: which form", 0) + "window.__probe.back = " + kCase +
                           ".trajectory.time_s.length; window.__png = 1; true";
  const json s = browse(server, "#example=none", "form_pager",
                        step(kReady, load) + step("true", turn) + step("true", away) + step("true", back) +
                            final_state("window.__png === 1"));
  ASSERT_FALSE(s.is_null());
  const json traj = table_at(s, "/trajectory");
  ASSERT_FALSE(traj.is_null()) << s["tables"].dump();
  EXPECT_EQ(traj["rows"], 60);
  EXPECT_EQ(traj["shown"], 25);
  EXPECT_EQ(traj["pager"], "rows 26–50 of 60");  // the page turned to stays turned
  EXPECT_TRUE(has(traj["columns"], "mach")) << traj;
  EXPECT_TRUE(has(traj["add_columns"], "+ qbar pa")) << traj;
  EXPECT_FALSE(has(traj["add_columns"], "+ mach")) << traj;
  EXPECT_EQ(s["probe"]["mach"], 60);
  EXPECT_EQ(s["probe"]["away"], json::object());
  EXPECT_EQ(s["probe"]["back"], 60);
  ASSERT_EQ(s["alternatives"].size(), 2u) << s["alternatives"];  // vehicle.aero's, then the trajectory's
  EXPECT_EQ(s["alternatives"][0]["chosen"], "AeroTables");
  EXPECT_EQ(s["alternatives"][1]["chosen"], "TrajectoryTable");
}

// An envelope's design in the form (the oneOf of one variable and a list of them): one variable
// is its fields; a 2-D envelope's two variables are a table with a row each; switching from the
// one to the list and back restores the variable.
TEST(UiPage, AnEnvelopesDesignIsOneVariablesFieldsOrARowPerVariable) {
  Server server;
  json c = json::parse(std::ifstream(std::string(ROLLRES_SOURCE_DIR) + "/examples/aerobee150.json"));
  c["design"] = {{"variable", "payload_mass_kg"}, {"from", 0}, {"to", 30}, {"points", 3}, {"station_m", 1.143}};
  c["criterion"] = {{"kind", "no_lock_in"}};
  const std::string load = load_case_js(c);
  const std::string fields = "window.__probe = {from_field: !!document.querySelector(\"[data-pointer=\\\"/design/from\\\"]\")}; ";
  const std::string to_list = fields + choose_alternative_js("design: which form", 1) + "window.__probe.list = " + kCase + ".design; true";
  const std::string add = click_table_button("/design", "+ row") + click_table_button("/design", "+ row") +
                          "window.__probe.rows = " + kCase + ".design.length; true";
  const std::string back = choose_alternative_js("design: which form", 0) + "window.__probe.back = " + kCase +
                           ".design.variable; window.__png = 1; true";
  const json s = browse(server, "#example=none&analysis=envelope", "form_design",
                        step(kReady, load) + step("true", to_list) + step("true", add) + step("true", back) +
                            final_state("window.__png === 1"));
  ASSERT_FALSE(s.is_null());
  EXPECT_EQ(s["probe"]["from_field"], true) << s["probe"];
  EXPECT_EQ(s["probe"]["list"], json::array());
  EXPECT_EQ(s["probe"]["rows"], 2);
  EXPECT_EQ(s["probe"]["back"], "payload_mass_kg");
  bool found = false;
  for (const auto& a : s["alternatives"])
    if (a["label"] == "design: which form") found = a["chosen"] == "EnvelopeVariable";
  EXPECT_TRUE(found) << s["alternatives"].dump();
}

TEST(UiPage, RunsTheAerobeeExampleInChromiumAndShowsThePlots) {
  Server server;
  // Run motion as a job, then again with a 20% larger c.g. offset, set through the form: the
  // charts overlay the two runs.
  const std::string second =
      "var f = document.querySelector(\"[data-pointer=\\\"/asymmetries/cg_offset_m\\\"] input\"); "
      "f.value = String(1.2 * Number(f.value)); f.dispatchEvent(new Event(\"change\")); "
      "document.getElementById(\"run\").click(); true";
  const std::string png_size =
      "rollresUi.fetchRendering(\"image/png\", true).then(r => { window.__png = r.blob ? r.blob.size : r.error; "
      "return rollresUi.fetchRendering(\"application/pdf\", true); }).then(r => { window.__pdf = r.blob ? r.blob.size : "
      "r.error; return true; })";
  const json s = browse(server, "#example=aerobee150&analysis=motion&run=1", "run",
                        step("document.body.dataset.state === \"done\" && rollresUi.runs.length === 1", second) +
                            step("document.body.dataset.state === \"done\" && rollresUi.runs.length === 2", png_size) +
                            final_state("window.__pdf !== undefined"));
  ASSERT_FALSE(s.is_null());
  ASSERT_EQ(s["state"], "done") << "status line: " << s["status"] << "\nsummary: " << s["summary"];
  EXPECT_TRUE(s["job_url"].is_string()) << "the run should have gone through a job";
  EXPECT_TRUE(s["result_keys"].dump().find("provenance") != std::string::npos);

  // The figures: the motion plots with both axes labelled with units, ticks, and drawn series.
  ASSERT_GE(s["plots"].size(), 5u) << s["plots"].dump();
  for (const auto& p : s["plots"]) {
    EXPECT_NE(p["x_label"].get<std::string>().find('('), std::string::npos) << p.dump();  // a unit
    EXPECT_NE(p["y_label"].get<std::string>().find('('), std::string::npos) << p.dump();
    EXPECT_GE(p["x_ticks"].get<int>(), 3);
    EXPECT_GE(p["y_ticks"].get<int>(), 3);
    ASSERT_FALSE(p["series"].empty()) << p.dump();
    EXPECT_EQ(p["legend"].size(), p["series"].size());
    // The main curve is drawn (long ones decimated to what can be seen, so not point for point).
    EXPECT_GE(p["series"][0]["points"].get<int>(), 10) << p.dump();
    EXPECT_GT(p["width"].get<double>(), 300) << "the plot is not laid out visibly";
  }
  EXPECT_NE(s["plots"].dump().find("αT"), std::string::npos);  // α with a subscript T

  // The interactive charts (uPlot canvases), each overlaying the two runs.
  ASSERT_GE(s["charts"].size(), 2u) << s["charts"].dump();
  for (const auto& c : s["charts"]) EXPECT_TRUE(c["canvas"]) << c.dump();
  EXPECT_EQ(s["charts"][0]["series"], 2) << "the α_T chart should overlay both runs";
  EXPECT_EQ(s["charts"][1]["series"], 4) << "p and p_res of both runs";

  // Figures are numbers to 4 significant digits with their units, not 16-digit floats.
  ASSERT_FALSE(s["values"].empty());
  bool with_unit = false;
  for (const auto& v : s["values"]) {
    const std::string text = v;
    EXPECT_FALSE(std::regex_search(text, std::regex("[0-9]\\.[0-9]{6,}"))) << text;
    with_unit = with_unit || std::regex_match(text, std::regex("[-0-9.e]+ (s|deg|deg/s)"));
  }
  EXPECT_TRUE(with_unit) << s["values"].dump();

  // Every download is offered and the server renders each: CSV, PNG and PDF.
  EXPECT_EQ(s["downloads_enabled"].size(), 5u) << s["downloads_enabled"].dump();
  ASSERT_TRUE(s["csv_header"].is_string()) << s.dump().substr(0, 300);
  EXPECT_EQ(s["csv_header"].get<std::string>().rfind("time_s,alpha_deg,beta_deg,alpha_t_deg", 0), 0u) << s["csv_header"];
  EXPECT_GT(s["extra"]["png"].get<double>(), 10000) << s["extra"];
  EXPECT_GT(s["extra"]["pdf"].get<double>(), 5000) << s["extra"];
  EXPECT_FALSE(s["progress"]["indeterminate"]);
  EXPECT_GT(s["screenshot"]["height"].get<int>(), 900);
}

TEST(UiPage, AJobShowsItsProgress) {
  Server server;
  const std::string mid = "document.body.dataset.state === \"running\" && rollresUi.progress && "
                          "rollresUi.progress.done >= 1 && rollresUi.progress.done < rollresUi.progress.total";
  const json s = browse(server, "#example=aerobee150", "job_progress",
                        step(kReady, run_request_js("contours", slow_contours_request())) + final_state(mid));
  ASSERT_FALSE(s.is_null());
  EXPECT_EQ(s["state"], "running");
  EXPECT_TRUE(s["job_url"].is_string());
  EXPECT_FALSE(s["progress"]["indeterminate"]);
  EXPECT_EQ(s["progress"]["max"], 10);
  EXPECT_GE(s["progress"]["value"].get<double>(), 1);
  EXPECT_NE(s["status"].get<std::string>().find("/10"), std::string::npos) << s["status"];
}

// The dynamic lock-in threshold (always a job): its progress counts runs besides
// orientations (progress.work), and its chart is the threshold against the orientation.
TEST(UiPage, TheLockInThresholdRunsAsAJobCountingRunsAndDrawsItsChart) {
  Server server;
  json c = json::parse(std::ifstream(std::string(ROLLRES_SOURCE_DIR) + "/examples/aerobee150.json"));
  c["options"] = {{"aero_model", "linear"}, {"orientations", 4}};
  const std::string done = "document.body.dataset.state === \"done\" && rollresUi.progress && rollresUi.progress.work && "
                           "rollresUi.progress.work.unit === \"runs\" && rollresUi.progress.work.done >= 4";
  const json s = browse(server, "#example=aerobee150", "lock_in_threshold",
                        step(kReady, run_request_js("lock-in-threshold", c.dump())) + final_state(done));
  expect_job_drew_chart(s, "lock-in threshold", 3, "threshold, largest passing offset, steady tolerance");
}

// The Monte Carlo (always a job): its progress counts samples besides shards, and its chart
// is the convergence of the lock-in probability with its interval.
TEST(UiPage, TheMonteCarloRunsAsAJobCountingSamplesAndDrawsItsChart) {
  Server server;
  json c = json::parse(std::ifstream(std::string(ROLLRES_SOURCE_DIR) + "/examples/aerobee150.json"));
  c["options"] = {{"aero_model", "linear"}, {"samples", 8}, {"shard_size", 2},
                  {"dispersions", {{"mass_scale", {{"distribution", "normal"}, {"mean", 1.0}, {"sigma", 0.02}}}}}};
  const std::string done = "document.body.dataset.state === \"done\" && rollresUi.progress && rollresUi.progress.work && "
                           "rollresUi.progress.work.unit === \"samples\" && rollresUi.progress.work.done === 8";
  const json s = browse(server, "#example=aerobee150", "monte_carlo",
                        step(kReady, run_request_js("monte-carlo", c.dump())) + final_state(done));
  expect_job_drew_chart(s, "lock-in probability", 3, "estimate, interval lower and upper");
}

// A 1-D envelope (three grid values and the bisection of the one bracket that crosses, at
// about 13 kg): a job whose progress counts runs, drawn as the margin curve along the variable.
TEST(UiPage, TheEnvelopeRunsAsAJobCountingRunsAndDrawsItsMarginCurve) {
  Server server;
  json c = json::parse(std::ifstream(std::string(ROLLRES_SOURCE_DIR) + "/examples/aerobee150.json"));
  c["design"] = {{"variable", "payload_mass_kg"}, {"from", 0}, {"to", 30}, {"points", 3}, {"station_m", 1.143}, {"tolerance", 5}};
  c["criterion"] = {{"kind", "no_lock_in"}};
  const std::string done = "document.body.dataset.state === \"done\" && rollresUi.progress && rollresUi.progress.work && "
                           "rollresUi.progress.work.unit === \"runs\" && rollresUi.progress.work.done >= 4";
  const json s = browse(server, "#example=aerobee150", "envelope", step(kReady, run_request_js("envelope", c.dump())) + final_state(done));
  expect_job_drew_chart(s, "criterion margin along the design variable", 1, "the margin curve");
}

TEST(UiPage, ACancelledJobSaysSoAndStopsItsProgressBar) {
  Server server;
  const std::string running = "document.body.dataset.state === \"running\" && rollresUi.jobUrl && "
                              "!document.getElementById(\"cancel\").disabled";
  const json s = browse(server, "#example=aerobee150", "cancelled",
                        step(kReady, run_request_js("contours", slow_contours_request())) +
                            step(running, "document.getElementById(\"cancel\").click(); true") +
                            final_state("document.body.dataset.state === \"cancelled\""));
  ASSERT_FALSE(s.is_null());
  EXPECT_EQ(s["state"], "cancelled");
  EXPECT_NE(s["status"].get<std::string>().find("cancelled"), std::string::npos) << s["status"];
  EXPECT_FALSE(s["progress"]["indeterminate"]) << "the progress bar keeps animating";
}

TEST(UiPage, AnErrorIsShownAtItsFieldAndTheProgressBarStops) {
  Server server;
  const std::string bad =
      "var f = document.querySelector(\"[data-pointer=\\\"/vehicle/reference_diameter_m\\\"] input\"); f.value = \"-1\"; "
      "f.dispatchEvent(new Event(\"change\")); document.getElementById(\"async\").checked = false; "
      "document.getElementById(\"run\").click(); true";
  const json s = browse(server, "#example=aerobee150&analysis=motion", "error",
                        step(kReady, bad) + final_state("document.body.dataset.state === \"error\""));
  ASSERT_FALSE(s.is_null());
  EXPECT_EQ(s["state"], "error");
  ASSERT_EQ(s["field_errors"].size(), 1u) << s["field_errors"].dump();
  EXPECT_EQ(s["field_errors"][0]["pointer"], "/vehicle/reference_diameter_m");
  EXPECT_FALSE(s["field_errors"][0]["text"].get<std::string>().empty());
  EXPECT_TRUE(s["form_visible"]);
  EXPECT_FALSE(s["progress"]["indeterminate"]) << "the progress bar keeps animating after the error";
  EXPECT_EQ(s["progress"]["value"], 0);
}

TEST(UiPage, ANarrowWindowHasNoSidewaysScroll) {
  Server server;
  const json s = browse(server, "#example=aerobee150&analysis=motion&run=1&async=0", "narrow", "--width 420");
  ASSERT_FALSE(s.is_null());
  EXPECT_EQ(s["state"], "done") << s["status"];
  EXPECT_LE(s["scroll_width"].get<int>(), s["inner_width"].get<int>() + 1) << "the page scrolls sideways";
  EXPECT_GE(s["charts"].size(), 2u);
  EXPECT_GE(s["plots"].size(), 5u);
}

// Without Chromium the page's tests fail, loudly: the driver exits non-zero (browse() then
// fails the test) and says what is missing; nothing is skipped.
TEST(UiPage, AMissingChromiumIsAFailureNotASkip) {
  int status = 0;
  const std::string out = rollres::testing::run_command(
      std::string("env PATH=/nonexistent /usr/bin/python3 ") + ROLLRES_SOURCE_DIR +
          "/tests/support/ui_browser.py http://127.0.0.1:9/ui /nonexistent/no_chromium.png 5 2>&1",
      &status);
  EXPECT_NE(status, 0) << out;
  EXPECT_NE(out.find("Chromium is not installed"), std::string::npos) << out;
}

// A server with --auth-token-file: the page loads (it is open), its API calls answer 401 and
// the page says to enter the token at the token field; once entered, the page starts again
// with it and runs (every call, the downloads too, carries the token).
TEST(UiPage, AServerWithATokenAsksForItAtTheTokenField) {
  Server server("ui-test-token.1");
  const std::string enter =
      "window.name = JSON.stringify({status: document.getElementById(\"status\").textContent, "
      "needed: document.getElementById(\"token-row\").classList.contains(\"needed\")}); "
      "var t = document.getElementById(\"token\"); t.value = \"ui-test-token.1\"; "
      "t.dispatchEvent(new Event(\"change\")); true";
  const std::string csv =
      "rollresUi.fetchRendering(\"text/csv\").then(r => { window.__png = r.text ? r.text.length : r.error; return true; })";
  const json s = browse(server, "#example=aerobee150&analysis=motion&run=1&async=0", "token",
                        step("document.body.dataset.state === \"error\" && rollresUi.unauthorized", enter) +
                            step("document.body.dataset.state === \"done\"", csv) +
                            final_state("window.__png !== undefined"));
  ASSERT_FALSE(s.is_null());
  const json before = json::parse(s["window_name"].get<std::string>());
  EXPECT_NE(before["status"].get<std::string>().find("401"), std::string::npos) << before;
  EXPECT_NE(before["status"].get<std::string>().find("token field"), std::string::npos) << before;
  EXPECT_TRUE(before["needed"]) << "the token field is not marked";
  EXPECT_EQ(s["state"], "done") << s["status"];
  EXPECT_FALSE(s["token_needed"]);
  EXPECT_GE(s["plots"].size(), 5u);
  EXPECT_GT(s["extra"]["png"].get<double>(), 1000) << "the CSV download (with the token): " << s["extra"];
}

}  // namespace
