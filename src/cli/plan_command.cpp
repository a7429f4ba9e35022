#include "cli/plan_command.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "cli/options.h"
#include "cli/render_command.h"
#include "core/errors.h"
#include "core/limits.h"
#include "core/temp_file.h"
#include "pipeline/render_frame.h"
#include "pipeline/sequence.h"
#include "scene/resolve_styles.h"
#include "scene/parse_text.h"

namespace fs = std::filesystem;

namespace inkline {

const char* const kPlanHelp = R"(Usage: inkline plan INPUT [render options] --chunks N [--warmup K] [--slurm FILE]

Splits an animation's frames (--frames, else the scene's timeline) into N chunks and prints
one `inkline render` command per chunk, one per line, ready for GNU parallel:

  inkline plan scene.xml --chunks 8 -o out/f-####.svg | parallel -j 8

Each command is the same INPUT and options, plus the chunk's --frames, --warmup (the frames
before the chunk, within the timeline, that it renders unwritten so that dash phases and hatch
strokes are carried into it as in an uninterrupted run), --resume (a re-run writes only the
frames missing) and --threads 1 unless --threads is given. --stats FILE.json becomes one file
per chunk (FILE.chunkI.json). The outputs must be a file per frame (#### in -o).

  --chunks N       the number of chunks (at most one per frame)
  --warmup K       frames rendered unwritten before each chunk (default 24: enough for the
                   carried state to settle, docs/distributed.md "Seams")
  --slurm FILE     write a Slurm array job script instead (#SBATCH --array=0-(N-1), task I
                   runs chunk I in the current folder, its log in inkline-JOB_TASK.log):
                   sbatch FILE; a task resubmitted alone (sbatch --array=I FILE) completes it
)";

namespace {

// The warm-up when none is given: docs/distributed.md, "Seams", measures what each K leaves.
constexpr int kDefaultWarmupFrames = 24;

[[noreturn]] void bad(const std::string& opt, const std::string& what) {
  throw InputError("inkline plan: option " + quote(opt) + ": " + what);
}

int whole_option(const std::string& opt, const std::string& text, int lo, int hi) {
  const double v = parse_number(opt, text);
  if (v != std::floor(v) || v < lo || v > hi)
    bad(opt, "must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " + text);
  return int(v);
}

// "s.json" → "s.chunk3.json": one stats file per chunk.
std::string chunk_stats_path(const std::string& path, int chunk) {
  const fs::path p(path);
  return (p.parent_path() / (p.stem().string() + ".chunk" + std::to_string(chunk) + p.extension().string())).string();
}

std::string frames_word(int first, int last) {
  return first == last ? std::to_string(first) : std::to_string(first) + "-" + std::to_string(last);
}

// What plan takes for itself; the rest of the command line goes to every chunk as it is.
struct PlanArgs {
  std::vector<std::string> render;  // INPUT and the render options, in order, without these
  int chunks = 0;
  int warmup = kDefaultWarmupFrames;
  std::string slurm_path;
  std::string stats_path;
  std::string frames;  // --frames: the frames split (each chunk gives its own)
  bool threads_given = false;
  bool help = false;
};

PlanArgs read_plan_args(int argc, char** argv) {
  PlanArgs p;
  const std::vector<std::string> args(argv + 1, argv + argc);
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) bad(a, "needs a value");
      return args[++i];
    };
    if (a == "--help" || a == "-h") p.help = true;
    else if (a == "--chunks") p.chunks = whole_option(a, value(), 1, limits::kMaxFrameNumber);
    else if (a == "--warmup") p.warmup = whole_option(a, value(), 0, limits::kMaxFrameNumber);
    else if (a == "--slurm") p.slurm_path = value();
    else if (a == "--stats") p.stats_path = value();
    else if (a == "--frames") p.frames = value();
    else {
      // Every other word goes on as it is, a flag with its value (so that a value that looks
      // like one of plan's own flags is not taken for it).
      p.render.push_back(a);
      const Setting<Scene>* s = find_flag(a);
      const bool takes_value = (s && s->type != SettingType::Bool) || a == "-o" || a == "--output" ||
                               a == "--threads";
      if (a == "--threads") p.threads_given = true;
      if (takes_value && i + 1 < args.size()) p.render.push_back(args[++i]);
    }
  }
  return p;
}

RenderArgs as_render_args(const std::vector<std::string>& words) {
  std::vector<std::string> args{"inkline", "render"};
  args.insert(args.end(), words.begin(), words.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  CliCommand cmd = parse_command_line(int(argv.size()), argv.data());
  return cmd.render;
}

std::string this_program() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("inkline") : self.string();
}

std::string slurm_script(const std::vector<std::string>& commands, const std::string& name) {
  std::error_code ec;
  const std::string here = fs::current_path(ec).string();
  std::string s = "#!/bin/bash\n";
  s += "# An inkline animation in " + std::to_string(commands.size()) +
       " chunks of frames, one Slurm array task each (written by `inkline plan`;\n"
       "# docs/distributed.md). Submit: sbatch THIS_FILE. A task re-run (Slurm's requeue, or\n"
       "# sbatch --array=I THIS_FILE) writes only the frames missing (--resume).\n";
  s += "#SBATCH --job-name=" + name + "\n";
  s += "#SBATCH --array=0-" + std::to_string(commands.size() - 1) + "\n";
  s += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  s += "#SBATCH --chdir=" + here + "\n";
  s += "#SBATCH --output=inkline-%A_%a.log\n";
  s += "set -euo pipefail\n";
  s += "case \"${SLURM_ARRAY_TASK_ID:?run this script with sbatch}\" in\n";
  for (size_t i = 0; i < commands.size(); ++i) s += "  " + std::to_string(i) + ") exec " + commands[i] + " ;;\n";
  s += "  *) echo \"inkline: this job has no chunk $SLURM_ARRAY_TASK_ID (0-" + std::to_string(commands.size() - 1) +
       ")\" >&2; exit 2 ;;\n";
  s += "esac\n";
  return s;
}

// What a warm-up cannot make equal to an uninterrupted run (docs/distributed.md, "Seams").
void warn_of_seams(const FrameOptions& opt) {
  FrameState in_sequence;
  in_sequence.sequence = true;
  if (uses_particles(opt, in_sequence) && opt.particles.settle == 0.0)
    std::cerr << "inkline: warning: dash phases carried with --phase-settle 0 never forget where a chunk "
                 "started, so every seam will show; --phase-settle 0.3 with --warmup 24 makes a seam like "
                 "any frame pair (docs/distributed.md, \"Seams\")\n";
  if (carries_hatching(opt))
    std::cerr << "inkline: warning: hatch strokes carried from frame to frame keep about half of their "
                 "carried share at a seam whatever the warm-up; only a warm-up from the first frame makes "
                 "a chunk equal to an uninterrupted run (docs/distributed.md, \"Seams\")\n";
}

}  // namespace

std::vector<Chunk> split_frames(int first, int last, int count, int warmup, int timeline_first) {
  std::vector<Chunk> out;
  const int64_t n = int64_t(last) - first + 1;
  for (int i = 0; i < count; ++i) {
    Chunk c;
    c.first = int(first + n * i / count);
    c.last = int(first + n * (i + 1) / count - 1);
    c.warmup = std::min(warmup, c.first - timeline_first);
    out.push_back(c);
  }
  return out;
}

std::string shell_quote(const std::string& word) {
  const bool plain = !word.empty() && std::all_of(word.begin(), word.end(), [](unsigned char c) {
    return std::isalnum(c) || std::string("-_./:=,+@%").find(char(c)) != std::string::npos;
  });
  if (plain) return word;
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

int plan_command(int argc, char** argv) {
  const PlanArgs p = read_plan_args(argc, argv);
  if (p.help) {
    std::cout << kPlanHelp;
    return 0;
  }
  if (p.chunks == 0) throw InputError("inkline plan: give --chunks N (see inkline plan --help)");
  std::vector<std::string> words = p.render;
  if (!p.frames.empty()) words.insert(words.end(), {"--frames", p.frames});
  const RenderArgs render = as_render_args(words);
  const Scene scene = make_scene(render);
  if (!is_sequence(scene))
    throw InputError(scene.source, "inkline plan splits an animation's frames, and this is a still: give "
                                   "--frames A-B (and what moves, e.g. --turntable 360)");
  for (const std::string& pattern : scene.output.patterns())
    if (pattern.find('#') == std::string::npos)
      throw InputError("inkline plan: output " + quote(pattern) +
                       " holds the whole sequence, and chunks write a file per frame: give -o with #### "
                       "(e.g. -o out/f-####.svg)");
  const SequencePlan plan = plan_sequence(scene);
  if (p.chunks > plan.frames.count())
    bad("--chunks", std::to_string(p.chunks) + " chunks of " + std::to_string(plan.frames.count()) +
                        " frames: at most one chunk per frame");

  warn_of_seams(frame_options(scene));

  // Each chunk: the same input and options, over the same timeline, its own frames.
  std::vector<std::string> common{this_program(), "render"};
  common.insert(common.end(), p.render.begin(), p.render.end());
  if (!scene.animation.has_frames)  // the timeline came from --frames: say it, or it would be the chunk's
    common.insert(common.end(), {"--timeline", frames_word(plan.timeline.first, plan.timeline.last)});
  if (!p.threads_given) common.insert(common.end(), {"--threads", "1"});  // the chunks share the cores
  std::vector<std::string> commands;
  const std::vector<Chunk> chunks =
      split_frames(plan.frames.first, plan.frames.last, p.chunks, p.warmup, plan.timeline.first);
  for (size_t i = 0; i < chunks.size(); ++i) {
    std::vector<std::string> words = common;
    words.insert(words.end(), {"--frames", frames_word(chunks[i].first, chunks[i].last), "--warmup",
                               std::to_string(chunks[i].warmup), "--resume"});
    if (!p.stats_path.empty()) words.insert(words.end(), {"--stats", chunk_stats_path(p.stats_path, int(i))});
    std::string line;
    for (const std::string& w : words) line += (line.empty() ? "" : " ") + shell_quote(w);
    commands.push_back(line);
  }
  if (p.slurm_path.empty()) {
    for (const std::string& c : commands) std::cout << c << '\n';
    return 0;
  }
  const std::string name = "inkline-" + fs::path(scene.source).stem().string();
  write_text_file(p.slurm_path, slurm_script(commands, shell_quote(name) == name ? name : "inkline"));
  std::cout << p.slurm_path << '\n';
  return 0;
}

}  // namespace inkline
