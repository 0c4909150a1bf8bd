#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.h"
#include "eval_report.h"
#include "uavnav/policy/agent.h"

namespace uavnav::apps {

void AddExportCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("export", "Write a policy-only file (actor + env metadata) from a checkpoint");
  cmd->footer(
      "Writes the actor's weights and the checkpoint's metadata (the env settings it was trained\n"
      "with) to --out: no critics, target networks, optimiser moments or trainer state. eval\n"
      "--checkpoint and bench methods load it like a model and fly the same actions; train\n"
      "--resume cannot continue from it.");
  struct Args {
    std::string checkpoint, out;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--checkpoint", a->checkpoint,
                  "A model.ckpt, best_model.ckpt or checkpoint.ckpt of uavnav train")->required();
  cmd->add_option("--out", a->out, "The policy file to write (e.g. models/hybrid_sac.policy)")->required();
  cmd->callback([a] {
    RequireOutputFolder("--out", a->out);
    policy::ExportPolicy(a->checkpoint, a->out);
    const auto before = std::filesystem::file_size(a->checkpoint);
    const auto after = std::filesystem::file_size(a->out);
    std::printf("exported %s (%llu bytes) -> %s (%llu bytes, %.1f %%)\n", a->checkpoint.c_str(),
                static_cast<unsigned long long>(before), a->out.c_str(),
                static_cast<unsigned long long>(after), 100.0 * after / before);
  });
}

}  // namespace uavnav::apps
