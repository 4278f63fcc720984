// skjump compare: two or more analysed jumps side by side on one page (analysis/compare_report.h).
#include <cstdio>
#include <iostream>

#include "analysis/compare_report.h"
#include "apps/commands.h"
#include "core/error.h"
#include "core/output_files.h"

namespace fs = std::filesystem;

namespace skjump::apps {
namespace {

struct CompareOptions {
  std::vector<std::string> folders;
  std::string out;
  bool force = false, quiet = false;
};

void Run(const CompareOptions& o) {
  if (o.folders.size() < 2)
    throw UsageError("give two or more results folders to compare" +
                     (o.folders.empty() ? std::string() : "; only " + o.folders[0] + " was given") +
                     ": skjump compare DIR_A DIR_B [...] --out DIR (each DIR written by 'skjump analyze --out DIR')");
  std::vector<ComparedJump> jumps;
  for (const std::string& folder : o.folders) {  // every folder checked before anything is written
    if (!o.quiet) std::cerr << "compare: reading " << folder << "\n";
    jumps.push_back(LoadComparedJump(folder));
  }
  OutputDirectory out(o.out, o.force);
  if (!o.quiet) std::cerr << "compare: writing " << (fs::path(o.out) / "compare.html").string() << "\n";
  out.Write("compare.html", RenderComparisonReport(jumps));
  out.Commit();
  std::printf("Compared %zu jumps: %s\n", jumps.size(), (fs::absolute(o.out) / "compare.html").lexically_normal().c_str());
}

}  // namespace

void AddCompareCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "compare",
      "Two or more analysed jumps side by side: videos synchronised at the take-off, posture and force values with "
      "their differences, the same plots overlaid (one colour per jump); one self-contained page, compare.html");
  auto o = std::make_shared<CompareOptions>();
  cmd->add_option("folders", o->folders, "Results folders written by 'skjump analyze --out DIR' (two or more; the first is the reference "
                                         "the differences are taken from)");
  cmd->add_option("--out", o->out, "Folder for compare.html (created; replaced only with --force)")->required();
  cmd->add_flag("--force", o->force, "Replace an existing output folder");
  cmd->add_flag("--quiet", o->quiet, "No progress messages");
  cmd->callback([o] { Run(*o); });
}

}  // namespace skjump::apps
