// Scale-out (docs/scale-out.md): streaming batch, deterministic shards,
// merge, resume, and the engine scripts of examples/cluster/ run on this
// machine (GNU parallel for real, Slurm's job array as a shell loop setting
// SLURM_ARRAY_TASK_ID).  Every comparison is against the unsharded run of
// the same input: merged output must be the same bytes.
#include "test_support.h"

#include "wrenchcert/batch.h"
#include "wrenchcert/fixtures.h"
#include "wrenchcert/shard.h"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using wrenchcert::testing_support::CliRun;
using wrenchcert::testing_support::read_file;
using wrenchcert::testing_support::run_shell;

namespace {

const std::string kSource = WRENCHCERT_SOURCE_DIR;
const std::string kExamples = kSource + "/examples/cluster";

class ScaleOut : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::temp_directory_path() / ("wrenchcert_scale_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(root_);
    fs::create_directories(root_ / "work");
    fs::create_directories(root_ / "scratch");
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(root_);
  }
  CliRun sh(const std::string& script) const { return run_shell(root_ / "work", root_ / "scratch", script); }
  std::string get(const std::string& name) const { return read_file((root_ / "work" / name).string()); }
  bool exists(const std::string& name) const { return fs::exists(root_ / "work" / name); }
  void put(const std::string& name, const std::string& text) const {
    std::ofstream(root_ / "work" / name, std::ios::binary) << text;
  }
  // The small tumbling sweep (6 x 7 grid, boundaries to 1e-4): seconds, not minutes.
  void small_sweep() const {
    nlohmann::json s = nlohmann::json::parse(read_file(kSource + "/cases/seed/tumbling.sweep"));
    s["parameters"][0]["steps"] = 6;
    s["parameters"][1]["steps"] = 7;
    s["refine_width"] = "1e-4";
    put("small.sweep", s.dump(1));
  }
  fs::path root_;
};

std::vector<nlohmann::json> json_lines(const std::string& text) {
  std::vector<nlohmann::json> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(nlohmann::json::parse(line));
  return out;
}

// --------------------------------------------------------------- shards

TEST(Shard, ParseAndSelection) {
  using wrenchcert::parse_shard;
  ASSERT_TRUE(parse_shard("0/1"));
  auto s = parse_shard("2/5");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->k, 2u);
  EXPECT_EQ(s->n, 5u);
  for (const char* bad : {"", "3", "3/3", "4/3", "1/0", "-1/3", "a/b", "1/2/3", " 1/2", "1/1000001"}) {
    std::string why;
    EXPECT_FALSE(parse_shard(bad, &why)) << bad;
    EXPECT_NE(why.find("K/N"), std::string::npos) << why;
  }
  // index mod n = k: of 10 items shard 2/5 takes 2 and 7; shard 3/4 of 2 items none.
  EXPECT_TRUE(s->takes(2));
  EXPECT_TRUE(s->takes(7));
  EXPECT_FALSE(s->takes(3));
  EXPECT_EQ(s->count(10), 2u);
  EXPECT_EQ((wrenchcert::Shard{3, 4}.count(2)), 0u);
  EXPECT_EQ((wrenchcert::Shard{0, 3}.count(1000)), 334u);  // 0, 3, ..., 999
  EXPECT_EQ((wrenchcert::Shard{2, 3}.count(1000)), 333u);  // 2, 5, ..., 998
}

TEST(Shard, CanonicalTextAndHash) {
  // The canonical text: keys sorted, no whitespace, non-integers as the
  // strings of their source text (docs/scale-out.md#case-hash).
  EXPECT_EQ(wrenchcert::canonical_case_text(R"({ "b": 0.50, "a": [1, 2e3], "c": "x" })", "t"),
            R"({"a":[1,"2e3"],"b":"0.50","c":"x"})");
  // FNV-1a 64 of "a" (the published test vector) and its continuation.
  EXPECT_EQ(wrenchcert::fnv1a64_hex("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(wrenchcert::hex64(wrenchcert::fnv1a64_continue(wrenchcert::fnv1a64("ab"), "c")),
            wrenchcert::fnv1a64_hex("abc"));
}

TEST_F(ScaleOut, BadShardOptionsAreUsageErrors) {
  for (const char* cmd : {"\"$W\" batch in.jsonl --shard 3/3 --out o.jsonl", "\"$W\" batch in.jsonl --shard x --out o.jsonl",
                          "\"$W\" batch in.jsonl --shard 0/2", "\"$W\" batch in.jsonl --resume",
                          "\"$W\" sweep s.sweep --shard 1/0 --out g", "\"$W\" certify a.json --shard 2/2 --out s.jsonl"}) {
    put("in.jsonl", "{}\n");
    put("s.sweep", read_file(kSource + "/cases/seed/tumbling.sweep"));
    CliRun r = sh(cmd);
    EXPECT_EQ(r.status, 64) << cmd << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << cmd;
  }
}

// --------------------------------------------------------------- batch

TEST_F(ScaleOut, BatchLinesErrorsAndIds) {
  const std::string seed = kSource + "/cases/seed/seed_force_controlled.json";
  fs::create_directories(root_ / "work" / "data" / "cases");
  fs::copy_file(seed, root_ / "work" / "data" / "cases" / "seed.json");
  nlohmann::json seed_case = nlohmann::json::parse(read_file(seed));
  put("data/corpus.jsonl", seed_case.dump() + "\n" +                     // line 1: a bare case, id = 1
                               "\n" +                                     // line 2: blank, skipped
                               R"({"id": "p", "path": "cases/seed.json"})" "\n"  // line 3: relative to data/
                               "{not json\n"                              // line 4
                               R"({"id": 9, "case": {"dimension": 2}})" "\n"     // line 5: invalid case
                               R"({"id": "m", "path": "cases/none.json"})" "\n"  // line 6: missing file
                               R"({"id": [1], "case": {}})" "\n"                 // line 7: bad id
                               "  \t\r\n"                                 // line 8: blank
                               R"({"id": "c", "case": )" + seed_case.dump() + "}\r\n");  // line 9, CRLF
  CliRun r = sh("\"$W\" batch data/corpus.jsonl --out out.jsonl -j 2");
  EXPECT_EQ(r.status, 2) << r.err;  // bad lines: exit 2 at the end, never an abort
  EXPECT_NE(r.out.find("7 case(s), 4 bad input"), std::string::npos) << r.out;
  auto lines = json_lines(get("out.jsonl"));
  ASSERT_EQ(lines.size(), 7u);
  // ids: the given one, else the 1-based line number (blank lines counted).
  EXPECT_EQ(lines[0]["id"], 1);
  EXPECT_EQ(lines[1]["id"], "p");
  EXPECT_EQ(lines[2]["id"], 4);
  EXPECT_EQ(lines[3]["id"], 9);
  EXPECT_EQ(lines[4]["id"], "m");
  EXPECT_EQ(lines[5]["id"], 7);
  EXPECT_EQ(lines[6]["id"], "c");
  // The analysis is the object analyze --json prints: for a path line, of
  // the resolved path (the case source names it).
  CliRun a = sh("\"$W\" analyze data/cases/seed.json --json");
  ASSERT_EQ(a.status, 0);
  EXPECT_EQ(lines[1]["analysis"], nlohmann::json::parse(a.out));
  // The case hash is fnv1a-64 of the canonical text, the same for the bare,
  // the wrapped and the referenced copy of one case.
  const std::string h = wrenchcert::fnv1a64_hex(wrenchcert::canonical_case_text(read_file(seed), "s"));
  EXPECT_EQ(lines[0]["case_hash"], h);
  EXPECT_EQ(lines[1]["case_hash"], h);
  EXPECT_EQ(lines[6]["case_hash"], h);
  EXPECT_EQ(lines[0]["analysis"]["case"]["source"], "data/corpus.jsonl:1");
  EXPECT_EQ(lines[6]["analysis"]["case"]["source"], "data/corpus.jsonl:9");
  // Error lines: message, pointer (into the line, or the case for "case"), line.
  EXPECT_EQ(lines[2]["error"]["line"], 4);
  EXPECT_EQ(lines[2]["error"]["pointer"], "");
  EXPECT_EQ(lines[2]["case_hash"], wrenchcert::fnv1a64_hex("{not json"));  // not JSON: the line's bytes
  EXPECT_NE(lines[2]["error"]["message"].get<std::string>().find("data/corpus.jsonl:4: malformed JSON"), std::string::npos);
  EXPECT_EQ(lines[3]["error"]["pointer"], "/case/contacts");
  EXPECT_EQ(lines[3]["error"]["line"], 5);
  EXPECT_EQ(lines[4]["error"]["pointer"], "/path");
  EXPECT_TRUE(lines[4]["case_hash"].is_null());
  EXPECT_NE(lines[4]["error"]["message"].get<std::string>().find("data/cases/none.json: does not exist"), std::string::npos);
  EXPECT_EQ(lines[5]["error"]["pointer"], "/id");
  EXPECT_TRUE(lines[0].contains("analysis"));
  // The same bytes for any -j, and on standard output.
  CliRun one = sh("\"$W\" batch data/corpus.jsonl --out one.jsonl -j 1 && exit 9");
  EXPECT_EQ(one.status, 2);
  EXPECT_EQ(get("one.jsonl"), get("out.jsonl"));
  CliRun out = sh("\"$W\" batch data/corpus.jsonl -j 3");
  EXPECT_EQ(out.status, 2);
  EXPECT_EQ(out.out, get("out.jsonl"));
  EXPECT_FALSE(exists("out.jsonl.partial"));
}

TEST_F(ScaleOut, Batch1000GeneratedCasesAsThreeShards) {
  // 1000 deterministic planar grasps; 3 shards merged = the single run.
  CliRun r = sh("/usr/bin/python3 '" + kExamples + "/gen_grasps.py' 1000 --dimension 2 --seed 7 > corpus.jsonl && "
                "\"$W\" batch corpus.jsonl --out single.jsonl -q && "
                "for k in 0 1 2; do \"$W\" batch corpus.jsonl --shard $k/3 --out shard.$k.jsonl -j 2 || exit; done && "
                "\"$W\" merge shard.2.jsonl shard.0.jsonl shard.1.jsonl --out merged.jsonl");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string single = get("single.jsonl");
  EXPECT_EQ(std::count(single.begin(), single.end(), '\n'), 1000);
  EXPECT_EQ(get("merged.jsonl"), single);
  // Each shard file: its header, then exactly the lines index mod 3 = k.
  auto s1 = json_lines(get("shard.1.jsonl"));
  ASSERT_EQ(s1.size(), 1u + 333u);
  wrenchcert::ShardHeader h = wrenchcert::read_shard_header(s1[0], "shard.1.jsonl");
  EXPECT_EQ(h.kind, "batch");
  EXPECT_EQ(h.items, 1000u);
  EXPECT_EQ(h.shard, (wrenchcert::Shard{1, 3}));
  EXPECT_EQ(h.input_hash, wrenchcert::fnv1a64_hex(get("corpus.jsonl")));
  EXPECT_EQ(s1[0]["covers"]["count"], 333);
  EXPECT_EQ(s1[1]["id"], "g1");
  EXPECT_EQ(s1[333]["id"], "g997");
}

TEST_F(ScaleOut, MergeRefusesMissingDuplicateAndForeignShards) {
  CliRun r = sh("/usr/bin/python3 '" + kExamples + "/gen_grasps.py' 20 --dimension 2 > a.jsonl && "
                "/usr/bin/python3 '" + kExamples + "/gen_grasps.py' 20 --dimension 2 --seed 2 > b.jsonl && "
                "for k in 0 1 2; do \"$W\" batch a.jsonl --shard $k/3 --out a.$k.jsonl || exit; done && "
                "\"$W\" batch b.jsonl --shard 1/3 --out b.1.jsonl && \"$W\" batch a.jsonl --shard 1/4 --out a.1of4.jsonl");
  ASSERT_EQ(r.status, 0) << r.err;
  struct Case {
    std::string files, message;
  };
  for (const Case& c : {Case{"a.0.jsonl a.2.jsonl", "shard 1/3 is missing"},
                        Case{"a.0.jsonl", "2 shards are missing: 1/3, 2/3"},
                        Case{"a.0.jsonl a.1.jsonl a.1.jsonl a.2.jsonl", "shard 1/3 is given twice: a.1.jsonl and a.1.jsonl"},
                        Case{"a.0.jsonl b.1.jsonl a.2.jsonl", "b.1.jsonl: is not a shard of the same run as a.0.jsonl: it belongs to another input"},
                        Case{"a.0.jsonl a.1of4.jsonl a.2.jsonl", "it is shard 1/4, a.0.jsonl is shard 0/3"},
                        Case{"a.0.jsonl a.jsonl", "a.jsonl: at /format: a wrenchcert shard file"}}) {
    CliRun m = sh("\"$W\" merge " + c.files + " --out m.jsonl");
    EXPECT_EQ(m.status, 2) << c.files;
    EXPECT_NE(m.err.find(c.message), std::string::npos) << c.files << "\n" << m.err;
    EXPECT_TRUE(m.out.empty());
    EXPECT_FALSE(exists("m.jsonl")) << c.files;
    EXPECT_FALSE(exists("m.jsonl.partial")) << c.files;
  }
}

TEST_F(ScaleOut, BatchResumeAfterKill) {
  // A spatial corpus slow enough to be killed halfway: the journal keeps the
  // finished lines, the final file does not exist, and --resume writes the
  // bytes of an uninterrupted run.
  CliRun r = sh("/usr/bin/python3 '" + kExamples + "/gen_grasps.py' 300 > corpus.jsonl && "
                "\"$W\" batch corpus.jsonl --shard 1/2 --out whole.jsonl -j 2 -q && "
                "\"$W\" batch corpus.jsonl --shard 1/2 --out s.jsonl -j 1 -q & pid=$!; "
                "while [ \"$(cat s.jsonl.partial 2>/dev/null | wc -l)\" -lt 20 ]; do sleep 0.02; done; "
                "kill -9 $pid; wait $pid; "
                "test -f s.jsonl && exit 7; printf '{\"id\":\"g4' >> s.jsonl.partial; "  // a cut-off last line
                "cp s.jsonl.partial killed.partial; "
                "\"$W\" batch corpus.jsonl --shard 1/2 --out s.jsonl -j 2 --resume");
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  EXPECT_EQ(get("s.jsonl"), get("whole.jsonl"));
  EXPECT_FALSE(exists("s.jsonl.partial"));
  // At least the 19 complete result lines after the journal header were reused.
  const auto pos = r.out.find(" reused");
  ASSERT_NE(pos, std::string::npos) << r.out;
  const auto start = r.out.rfind(", ", pos);
  EXPECT_GE(std::stoi(r.out.substr(start + 2, pos - start - 2)), 19) << r.out;
  // Resume of a finished run reuses everything and changes no byte.
  CliRun again = sh("\"$W\" batch corpus.jsonl --shard 1/2 --out s.jsonl --resume");
  EXPECT_EQ(again.status, 0);
  EXPECT_NE(again.out.find("150 reused"), std::string::npos) << again.out;
  EXPECT_EQ(get("s.jsonl"), get("whole.jsonl"));
  // A changed line is analysed again: case hashes decide.
  CliRun changed = sh("sed 's/\"mu\":\"1\\/4\"/\"mu\":\"1\\/5\"/' corpus.jsonl > c2.jsonl && mv c2.jsonl corpus.jsonl && "
                      "\"$W\" batch corpus.jsonl --shard 1/2 --out s.jsonl --resume && "
                      "\"$W\" batch corpus.jsonl --shard 1/2 --out fresh.jsonl");
  EXPECT_EQ(changed.status, 0) << changed.err;
  EXPECT_EQ(get("s.jsonl").substr(get("s.jsonl").find('\n')), get("fresh.jsonl").substr(get("fresh.jsonl").find('\n')));
  EXPECT_EQ(changed.out.find("150 reused"), std::string::npos) << changed.out;
}

// --------------------------------------------------------------- certify

TEST_F(ScaleOut, CertifyShardsMergeAndResume) {
  const std::string c = kSource + "/cases/";
  const std::string cases = "'" + c + "seed/seed_force_controlled.json' '" + c + "planar_box_tipping_limit.json' '" + c +
                            "spatial_pinch_with_rest.json' '" + c + "borderline/slipping_limit.json' '" + c +
                            "planar_wall_no_support.json'";
  CliRun r = sh("\"$W\" certify " + cases + " --out single >/dev/null && "
                "\"$W\" certify " + cases + " --shard 1/2 --out s1.jsonl && \"$W\" certify " + cases +
                " --shard 0/2 --out s0.jsonl && \"$W\" merge s1.jsonl s0.jsonl --out merged");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const auto& e : fs::directory_iterator(root_ / "work" / "single")) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(get("merged/" + name), read_file(e.path().string())) << name;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(root_ / "work" / "merged"), fs::directory_iterator()), 5);
  // --resume keeps current references and rewrites a stale one with the same bytes.
  const std::string seed_ref = get("single/seed_force_controlled.reference.json");
  put("single/seed_force_controlled.reference.json", "{\"format\": \"wrenchcert-reference\"}\n");
  CliRun again = sh("\"$W\" certify " + cases + " --out single --resume");
  EXPECT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.out.find("wrote single/seed_force_controlled.reference.json"), std::string::npos) << again.out;
  EXPECT_NE(again.out.find("kept single/planar_box_tipping_limit.reference.json (current)"), std::string::npos) << again.out;
  EXPECT_EQ(get("single/seed_force_controlled.reference.json"), seed_ref);
  CliRun shard_again = sh("\"$W\" certify " + cases + " --shard 1/2 --out s1.jsonl --resume");
  EXPECT_NE(shard_again.out.find("2 reused"), std::string::npos) << shard_again.out;
}

// --------------------------------------------------------------- sweeps and engines

TEST_F(ScaleOut, SweepAsFourShardsThroughGnuParallel) {
  small_sweep();
  // ":" in an sshloginfile is this machine: the --sshloginfile route, locally.
  put("nodes", ":\n");
  CliRun r = sh("\"$W\" sweep small.sweep --out single --map single.svg --zmap single_z.png -q >/dev/null && "
                "WRENCHCERT=\"$W\" JOBS=2 SSHLOGINFILE=nodes '" + kExamples +
                "/parallel_sweep.sh' small.sweep 4 merged shards -- --map merged.svg --zmap merged_z.png");
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  for (const char* f : {".json", ".csv", ".svg", "_z.png"}) EXPECT_EQ(get(std::string("merged") + f), get(std::string("single") + f)) << f;
  EXPECT_FALSE(get("single.json").empty());
  // Refinement really was sharded: every refine shard has boundary lines,
  // and the grid map is the bytes of the grid pass run as shard 0/1.
  for (int k = 0; k < 4; ++k) EXPECT_GT(json_lines(get("shards/refine." + std::to_string(k) + ".jsonl")).size(), 1u) << k;
  CliRun whole = sh("\"$W\" sweep small.sweep --shard 0/1 --out grid01.jsonl");
  EXPECT_EQ(whole.status, 0);
  EXPECT_EQ(get("grid01.jsonl"), get("shards/grid.jsonl"));
  // parallel --resume: a rerun finds every shard in the joblog and redoes nothing.
  const auto before = fs::last_write_time(root_ / "work" / "shards" / "grid.0.jsonl");
  CliRun rerun = sh("WRENCHCERT=\"$W\" JOBS=2 '" + kExamples + "/parallel_sweep.sh' small.sweep 4 merged shards");
  EXPECT_EQ(rerun.status, 0) << rerun.err;
  EXPECT_EQ(fs::last_write_time(root_ / "work" / "shards" / "grid.0.jsonl"), before);
  EXPECT_EQ(get("merged.json"), get("single.json"));
}

TEST_F(ScaleOut, SweepMergeRefusesWrongSets) {
  small_sweep();
  CliRun r = sh("for k in 0 1; do \"$W\" sweep small.sweep --shard $k/2 --out g$k.jsonl || exit; done && "
                "\"$W\" merge g0.jsonl g1.jsonl --out grid.jsonl && "
                "\"$W\" sweep small.sweep --refine grid.jsonl --shard 0/2 --out r0.jsonl && "
                "\"$W\" sweep small.sweep --refine grid.jsonl --shard 1/2 --out r1.jsonl && "
                "sed 's/\"1e-4\"/\"1e-3\"/' small.sweep > other.sweep && "
                "\"$W\" sweep other.sweep --shard 0/1 --out other_grid.jsonl");
  ASSERT_EQ(r.status, 0) << r.err;
  struct Case {
    std::string args, message;
  };
  for (const Case& c : {Case{"merge grid.jsonl r0.jsonl --out x", "shard 1/2 is missing"},
                        Case{"merge g0.jsonl --out x", "shard 1/2 is missing"},
                        Case{"merge other_grid.jsonl r0.jsonl r1.jsonl --out x", "not of another spec"},
                        Case{"merge g0.jsonl r0.jsonl r1.jsonl --out x", "the whole grid map (merge the grid shards first)"},
                        Case{"sweep other.sweep --refine grid.jsonl --shard 0/1 --out x", "the grid map of this spec"},
                        Case{"sweep small.sweep --refine g0.jsonl --shard 0/1 --out x", "not shard 0/2"}}) {
    CliRun m = sh("\"$W\" " + c.args);
    EXPECT_EQ(m.status, 2) << c.args;
    EXPECT_NE(m.err.find(c.message), std::string::npos) << c.args << "\n" << m.err;
    EXPECT_FALSE(exists("x.json") || exists("x")) << c.args;
  }
  CliRun pictures = sh("\"$W\" sweep small.sweep --shard 0/2 --out g.jsonl --map m.svg");
  EXPECT_EQ(pictures.status, 64);
  EXPECT_NE(pictures.err.find("merge draws the pictures"), std::string::npos) << pictures.err;
}

TEST_F(ScaleOut, SlurmScriptsUnderAShellLoop) {
  // No Slurm daemon: the loop plays the job array, setting SLURM_ARRAY_TASK_ID.
  small_sweep();
  CliRun r = sh("/usr/bin/python3 '" + kExamples + "/gen_grasps.py' 60 --dimension 2 > corpus.jsonl && "
                "printf '{broken\\n' >> corpus.jsonl && "
                "\"$W\" batch corpus.jsonl --out single.jsonl -q; test $? -eq 2 || exit 5; "
                "export WRENCHCERT=\"$W\" CORPUS=corpus.jsonl OUT=shards SPEC=small.sweep PREFIX=sw MAP=sw.svg; "
                "for k in 0 1 2 3; do SLURM_ARRAY_TASK_ID=$k SLURM_ARRAY_TASK_COUNT=4 bash '" + kExamples +
                "/slurm_batch.sbatch' || exit 6; done; "
                "RESULT=merged.jsonl bash '" + kExamples + "/slurm_merge.sbatch'; test $? -eq 2 || exit 8; "
                "for k in 0 1 2; do SLURM_ARRAY_TASK_ID=$k SLURM_ARRAY_TASK_COUNT=3 STEP=grid bash '" + kExamples +
                "/slurm_sweep.sbatch' || exit 9; done; "
                "STEP=merge-grid bash '" + kExamples + "/slurm_sweep.sbatch' && "
                "for k in 0 1 2; do SLURM_ARRAY_TASK_ID=$k SLURM_ARRAY_TASK_COUNT=3 STEP=refine bash '" + kExamples +
                "/slurm_sweep.sbatch' || exit 10; done; "
                "STEP=merge bash '" + kExamples + "/slurm_sweep.sbatch' && "
                "\"$W\" sweep small.sweep --out single --map single.svg -q");
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  EXPECT_EQ(get("merged.jsonl"), get("single.jsonl"));
  EXPECT_NE(get("single.jsonl").find("\"error\""), std::string::npos);
  for (const char* f : {".json", ".csv", ".svg"}) EXPECT_EQ(get(std::string("sw") + f), get(std::string("single") + f)) << f;
  // Outside a job array the task script says so instead of guessing a shard.
  CliRun bare = sh("CORPUS=corpus.jsonl SHARDS=4 bash '" + kExamples + "/slurm_batch.sbatch'");
  EXPECT_NE(bare.status, 0);
  EXPECT_NE(bare.err.find("SLURM_ARRAY_TASK_ID"), std::string::npos) << bare.err;
}

TEST_F(ScaleOut, GnuParallelBatchWithJoblogResume) {
  CliRun r = sh("/usr/bin/python3 '" + kExamples + "/gen_grasps.py' 90 --dimension 2 > corpus.jsonl && "
                "\"$W\" batch corpus.jsonl --out single.jsonl -q && "
                "WRENCHCERT=\"$W\" JOBS=2 '" + kExamples + "/parallel_batch.sh' corpus.jsonl 3 merged.jsonl shards && "
                "test \"$(wc -l < shards/joblog)\" -eq 4");  // a header and one line per shard
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  EXPECT_EQ(get("merged.jsonl"), get("single.jsonl"));
}

}  // namespace

namespace {

// The fenced block after `marker` in docs/scale-out.md.
std::string doc_block(const std::string& marker) {
  const std::string doc = read_file(kSource + "/docs/scale-out.md");
  const std::string open = "<!-- " + marker + " -->\n```\n";
  const auto a = doc.find(open);
  if (a == std::string::npos) return "(no block " + marker + ")";
  const auto b = doc.find("```", a + open.size());
  return doc.substr(a + open.size(), b - a - open.size());
}

TEST_F(ScaleOut, DocumentedErrorLinesAreTheProgramsOutput) {
  const std::string corpus = kSource + "/docs/examples/bad_lines.jsonl";
  EXPECT_EQ(doc_block("scale-out example corpus"), read_file(corpus));
  CliRun r = sh("cd '" + kSource + "' && \"$W\" batch docs/examples/bad_lines.jsonl");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(doc_block("scale-out example output"), r.out) << "docs/scale-out.md's example is stale: paste the program's output";
}

}  // namespace
