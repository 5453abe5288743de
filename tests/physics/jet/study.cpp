// SPDX-License-Identifier: MIT
// Study points and studies (jet/study.hpp): the seeds of a point run on several threads give the
// same figures, bit for bit, as one after the other, and each seed is the run run_jet gives it
// alone; the paper's study is the 18 points of its figures; the command line names what it
// refuses.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <moreau/contact/laws/frictionless.hpp>
#include <moreau/jet.hpp>

using namespace moreau;

namespace {
// Frictionless point masses without drag on a short column: a cheap, complete jet run.
struct cheap_jet : defaults<double> {
  using kinematics = translation_only;
  using contact_law = contact::frictionless;
};

jet::jet_parameters short_column() {
  jet::jet_parameters p;
  p.column_height = 1.0e-3;
  p.standoff = 2e-3;
  return p;
}
}  // namespace

TEST_CASE("the seeds of a point give the same figures on 1 and 3 threads, each seed its own run", "[jet][study]") {
  const jet::jet_parameters p = short_column();
  const auto one = jet::run_point<cheap_jet>(p, {.seeds = 3, .jobs = 1});
  const auto three = jet::run_point<cheap_jet>(p, {.seeds = 3, .jobs = 3});
  REQUIRE(one.runs.size() == 3);
  REQUIRE(three.runs.size() == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(one.runs[k].parameters.seed == p.seed + k);
    CHECK(three.runs[k].parameters.seed == p.seed + k);
    CHECK(one.runs[k].sensor->forces() == three.runs[k].sensor->forces());
    CHECK(one.ensemble.runs[k].fit.gaussian_radius == three.ensemble.runs[k].fit.gaussian_radius);
  }
  CHECK(one.ensemble.pooled.fit.gaussian_radius == three.ensemble.pooled.fit.gaussian_radius);
  CHECK(one.ensemble.pooled.fit.peak_pressure == three.ensemble.pooled.fit.peak_pressure);
  // Seed 2 of the point is the run of seed p.seed + 2 alone; the seeds differ from each other.
  jet::jet_parameters q = p;
  q.seed = p.seed + 2;
  CHECK(jet::run_jet<cheap_jet>(q).sensor->forces() == three.runs[2].sensor->forces());
  CHECK(one.runs[0].sensor->forces() != one.runs[1].sensor->forces());
}

TEST_CASE("a study runs its points in order on any thread count and writes one CSV row per point", "[jet][study]") {
  std::vector<jet::jet_parameters> points(2, short_column());
  points[1].standoff = 4e-3;
  std::vector<std::size_t> finished;
  const auto results = jet::run_study<cheap_jet>(points, {.seeds = 1, .jobs = 2},
                                                 [&](const jet::study_point&, std::size_t done, std::size_t total) {
                                                   CHECK(total == 2);
                                                   finished.push_back(done);
                                                 });
  REQUIRE(results.size() == 2);
  CHECK(finished == std::vector<std::size_t>{1, 2});
  CHECK(results[0].h_mm == Approx(2.0));
  CHECK(results[1].h_mm == Approx(4.0));
  std::ostringstream csv;
  jet::write_study_csv(csv, results);
  const std::string text = csv.str();
  CHECK(text.rfind(jet::study_csv_header, 0) == 0);
  CHECK(std::count(text.begin(), text.end(), '\n') == 3);
}

TEST_CASE("the paper's study is Cv = 0 over h = 0, 3..10 mm, then h = 10 mm over Cv = 1..5 %", "[jet][study]") {
  const auto points = jet::paper_study_points({});
  REQUIRE(points.size() == 18);
  CHECK(points[0].standoff == 0.0);
  CHECK(points[1].standoff == Approx(3e-3));
  CHECK(points[8].standoff == Approx(10e-3));
  for (std::size_t k = 0; k < 9; ++k) CHECK(points[k].abrasive_volume_ratio == 0.0);
  for (std::size_t k = 9; k < 18; ++k) CHECK(points[k].standoff == Approx(10e-3));
  CHECK(points[9].abrasive_volume_ratio == Approx(0.01));
  CHECK(points[17].abrasive_volume_ratio == Approx(0.05));
}

TEST_CASE("the jet command line reads every jet flag in its units and names what it refuses", "[jet][study][bad_input]") {
  using Catch::Matchers::Contains;
  const auto read = [](std::vector<std::string> args, jet::jet_parameters& p, jet::point_options& o) {
    std::vector<char*> argv;
    static std::string program = "test";
    argv.push_back(program.data());
    for (auto& a : args) argv.push_back(a.data());
    for (int i = 1; i < int(argv.size()); ++i)
      if (!jet::read_jet_flag(int(argv.size()), argv.data(), i, p, o))
        throw jet::command_line_error(std::string("unknown option '") + argv[std::size_t(i)] + "'");
  };
  jet::jet_parameters p;
  jet::point_options o;
  read({"--h", "7", "--cv", "2.5", "--column", "3", "--seeds", "4", "--jobs", "2", "--diagnostics", "--seed", "9"}, p, o);
  CHECK(p.standoff == Approx(7e-3));
  CHECK(p.abrasive_volume_ratio == Approx(0.025));
  CHECK(p.column_height == Approx(3e-3));
  CHECK(p.seed == 9);
  CHECK(o.seeds == 4);
  CHECK(o.jobs == 2);
  CHECK(o.diagnostics);
  CHECK(o.fit == jet::footprint_fit::single);
  read({"--fit", "double"}, p, o);
  CHECK(o.fit == jet::footprint_fit::double_gaussian);
  CHECK_THROWS_WITH(read({"--fit", "triple"}, p, o), Contains("--fit: 'triple' is not a known fit"));
  CHECK_THROWS_WITH(read({"--h", "abc"}, p, o), Contains("--h: 'abc' is not a number"));
  CHECK_THROWS_WITH(read({"--h", "200"}, p, o), Contains("--h: 200 is outside the accepted range [0, 100]"));
  CHECK_THROWS_WITH(read({"--cv"}, p, o), Contains("--cv needs a value"));
  CHECK_THROWS_WITH(read({"--seeds", "0"}, p, o), Contains("--seeds: 0 is outside the accepted range"));
  CHECK_THROWS_WITH(read({"--speed", "3"}, p, o), Contains("unknown option '--speed'"));
  std::ostringstream help;
  jet::print_jet_flags(help, {});
  CHECK_THAT(help.str(), Contains("--h ") && Contains("(default 10)") && Contains("--jobs"));
}

TEST_CASE("analysing a flight too short for the footprint to form is refused", "[jet][study][bad_input]") {
  jet::jet_parameters p = short_column();
  p.end_time = 2e-6;  // the front reaches the target at h/v0 ≈ 4.5 µs
  const jet::jet_run run = jet::run_jet<cheap_jet>(p);
  CHECK_THROWS_WITH(jet::analyze(run), Catch::Matchers::Contains("the run ends before the footprint has formed"));
}

TEST_CASE("a jet flight checkpointed and restarted gives the run's sensor history bit for bit", "[jet][study][checkpoint]") {
  jet::jet_parameters p = short_column();
  const jet::jet_run whole = jet::run_jet<cheap_jet>(p);
  const std::size_t steps = whole.sensor->step_count();
  REQUIRE(steps > 400);
  jet::jet_parameters first = p;
  first.checkpoint_file = "moreau_test_jet.ckpt";
  first.checkpoint_every = 200;
  const jet::jet_run checkpointed = jet::run_jet<cheap_jet>(first);  // writes at steps 200, 400, ...
  CHECK(checkpointed.sensor->forces() == whole.sensor->forces());    // writing changes nothing
  jet::jet_parameters again = p;
  again.restart_file = first.checkpoint_file;  // the last file written: step 200 × ⌊steps/200⌋
  std::size_t observed_steps = 0;              // counted here, not by the run
  const jet::jet_run restarted =
      jet::run_jet<cheap_jet>(again, jet::no_progress{}, [&](const auto&, const step_report&) { ++observed_steps; });
  std::remove(first.checkpoint_file.c_str());
  // The same history from a run that ignored the file and flew from launch would prove nothing:
  // the restarted flight takes only the steps after the last checkpoint.
  const std::size_t last_checkpoint = steps / 200 * 200;
  CHECK(restarted.resumed_from_step == last_checkpoint);
  CHECK(observed_steps == steps - last_checkpoint);
  CHECK(restarted.steps_in_process == steps - last_checkpoint);
  CHECK(whole.steps_in_process == steps);
  CHECK(restarted.sensor->forces() == whole.sensor->forces());
  CHECK(restarted.sensor->times() == whole.sensor->times());
  CHECK(restarted.beads_removed == whole.beads_removed);
  CHECK(restarted.flight.steps == whole.flight.steps);
  CHECK(jet::analyze(restarted).fit.gaussian_radius == jet::analyze(whole).fit.gaussian_radius);
  // A study or an ensemble of seeds refuses a checkpoint file (one file per run).
  CHECK_THROWS_WITH(jet::run_point<cheap_jet>(first, {.seeds = 2}), Catch::Matchers::Contains("one seed"));
}

// A study killed half-way resumes (jet/run_store.hpp): a study stopped after its first point (here
// by an exception from `done`, as a kill would, the point's runs already in the folder) and run
// again flies only the second point and writes the uninterrupted study's CSV, wall time aside. A
// run of other parameters is refused with the field named; a file cut short, with the file named.
TEST_CASE("a study stopped after its first point resumes from the stored runs to the same CSV", "[jet][study][resume]") {
  std::vector<jet::jet_parameters> points(2, short_column());
  points[1].standoff = 4e-3;
  const std::filesystem::path folder = "moreau_test_study_runs";
  std::filesystem::remove_all(folder);
  const auto csv_without_wall = [](const std::vector<jet::study_point>& results) {
    std::ostringstream out;
    jet::write_study_csv(out, results);
    std::istringstream in(out.str());
    std::string text, line;
    while (std::getline(in, line)) text += line.substr(0, line.rfind(',')) + "\n";  // wall_s is the last column
    return text;
  };
  const jet::point_options plain{.seeds = 1, .jobs = 1};
  const auto uninterrupted = jet::run_study<cheap_jet>(points, plain, [](const auto&, std::size_t, std::size_t) {});
  jet::point_options stored = plain;
  stored.run_store = folder;
  struct stopped {};
  CHECK_THROWS_AS(jet::run_study<cheap_jet>(points, stored, [](const auto&, std::size_t, std::size_t) { throw stopped{}; }),
                  stopped);
  std::size_t files = 0;
  for (const auto& f : std::filesystem::directory_iterator(folder)) files += f.path().extension() == ".run";
  CHECK(files == 1);  // the first point's run
  const auto resumed = jet::run_study<cheap_jet>(points, stored, [](const auto&, std::size_t, std::size_t) {});
  CHECK(resumed[0].stored_runs == 1);
  CHECK(resumed[1].stored_runs == 0);
  CHECK(csv_without_wall(resumed) == csv_without_wall(uninterrupted));
  CHECK(resumed[1].runs[0].sensor->forces() == uninterrupted[1].runs[0].sensor->forces());
  const auto again = jet::run_study<cheap_jet>(points, stored, [](const auto&, std::size_t, std::size_t) {});
  CHECK(again[0].stored_runs + again[1].stored_runs == 2);  // everything from the folder now
  CHECK(csv_without_wall(again) == csv_without_wall(uninterrupted));

  jet::jet_parameters other = points[0];
  other.water_friction = 0.3;
  CHECK_THROWS_WITH(jet::run_point<cheap_jet>(other, stored), Catch::Matchers::Contains("water_friction=0.29999"));
  const auto file = jet::run_store_for<cheap_jet>(folder).file_of(points[0]);
  std::filesystem::resize_file(file, std::filesystem::file_size(file) / 2);
  CHECK_THROWS_WITH(jet::run_point<cheap_jet>(points[0], stored), Catch::Matchers::Contains(file.string()));
  CHECK_THROWS_WITH(jet::run_point<cheap_jet>(points[0], {.seeds = 1, .diagnostics = true, .run_store = folder}),
                    Catch::Matchers::Contains("a store of finished runs keeps the runs"));
  std::filesystem::remove_all(folder);
}

// A run packed to bytes and back (jet/run_transfer.hpp, what an MPI rank sends rank 0) is analysed
// to the same figures, bit for bit, and writes the same study.csv row; bytes that are not a run,
// or are cut short, are refused with what is wrong named.
TEST_CASE("a run packed to bytes and back gives the same analysis and study row", "[jet][study]") {
  jet::jet_parameters p = short_column();
  p.abrasive_volume_ratio = 0.05;  // abrasive flags and the phases travel too
  const jet::jet_run run = jet::run_jet<cheap_jet>(p);
  const std::string bytes = jet::pack_run(run);
  const jet::jet_run back = jet::unpack_run(bytes, run.parameters, "test");
  REQUIRE(back.sensor.has_value());
  CHECK(back.sensor->forces() == run.sensor->forces());
  CHECK(back.sensor->times() == run.sensor->times());
  CHECK(back.sample.phases.is_abrasive == run.sample.phases.is_abrasive);
  CHECK(back.sample.phases.abrasive_count > 0);
  CHECK(back.sample.beads == run.sample.beads);
  CHECK(back.flight.steps == run.flight.steps);
  const jet::jet_result a = jet::analyze(run), b = jet::analyze(back);
  CHECK(a.fit.gaussian_radius == b.fit.gaussian_radius);
  CHECK(a.fit.peak_pressure == b.fit.peak_pressure);
  CHECK(a.profile.mean_pressure == b.profile.mean_pressure);
  CHECK(a.force_eq5 == b.force_eq5);
  // The same study row, once the point's wall time is the same.
  std::vector<jet::jet_run> runs_a, runs_b;
  runs_a.push_back(run);
  runs_b.push_back(back);
  std::vector<std::optional<jet::impact_diagnostics>> none;
  const auto point_a = jet::detail::analyze_point({}, std::move(runs_a), none, 1.0);
  const auto point_b = jet::detail::analyze_point({}, std::move(runs_b), none, 1.0);
  std::ostringstream row_a, row_b;
  jet::write_study_row(row_a, point_a);
  jet::write_study_row(row_b, point_b);
  CHECK(row_a.str() == row_b.str());

  CHECK_THROWS_WITH(jet::unpack_run(bytes.substr(0, bytes.size() / 2), run.parameters, "half"),
                    Catch::Contains("'half'"));
  CHECK_THROWS_WITH(jet::unpack_run(bytes + "x", run.parameters, "longer"), Catch::Contains("bytes left"));
  CHECK_THROWS_AS(jet::pack_run(jet::jet_run{}), moreau::error);  // never flown: no sensor
}

// A point run with footprint_fit::double_gaussian carries the double fit of its pooled rings: its
// RSS is never above the single fit's (the single is nested in it), the single beside it is the
// point's own pooled fit, and the result line and study_double_gaussian.csv carry it.
TEST_CASE("a point fitted with the double Gaussian reports it beside the single fit", "[jet][study]") {
  const auto r = jet::run_point<cheap_jet>(short_column(), {.seeds = 2, .fit = jet::footprint_fit::double_gaussian});
  REQUIRE(r.double_fit.has_value());
  const auto& d = *r.double_fit;
  CHECK(d.single.gaussian_radius == r.ensemble.pooled.fit.gaussian_radius);
  CHECK(d.residual_sum_of_squares <= d.single.residual_sum_of_squares);
  CHECK(d.correlation_percent >= d.single.correlation_percent - 1e-9);
  CHECK(d.force == r.ensemble.pooled.profile.mean_force);
  const std::string line = jet::result_line(r);
  CHECK_THAT(line, Catch::Matchers::Contains("double_gaussian_correlation_percent=") &&
                       Catch::Matchers::Contains("double_gaussian_warranted="));
  std::ostringstream csv;
  const std::vector<jet::study_point> points{r};
  jet::write_double_gaussian_csv(csv, points);
  CHECK_THAT(csv.str(), Catch::Matchers::StartsWith("h_mm,cv_percent,single_rg_mm"));
  const auto plain = jet::run_point<cheap_jet>(short_column(), {.seeds = 1});
  CHECK_FALSE(plain.double_fit.has_value());
  CHECK_THAT(jet::result_line(plain), !Catch::Matchers::Contains("double_gaussian"));
}
