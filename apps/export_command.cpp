#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.h"
#include "eval_report.h"
#include "uavnav/core/config_error.h"
#include "uavnav/hybrid/checkpoint_env.h"
#include "uavnav/policy/actor_export.h"
#include "uavnav/policy/agent.h"

namespace uavnav::apps {
namespace {

// What the numbers mean, from the checkpoint's env record: the observation it reads and how
// UavNavEnv turns the action into a velocity command (ActionToVelocity), as metadata and prose.
void DescribeEnv(const policy::CheckpointInfo& info, policy::ExportDescription* description) {
  const std::string dims = std::to_string(info.observation_dim) + " floats";
  if (info.metadata.count("env.observation") == 0) {
    description->notes = "Observation: " + dims + ". Action: " + std::to_string(info.action_dim) +
                         " floats in [-1, 1]. The checkpoint records no uavnav env.";
    return;
  }
  const hybrid::EnvConfig env = hybrid::ApplyEnvMetadata(hybrid::EnvConfig{}, info.metadata);
  const std::string observation = hybrid::ToString(env.observation);
  const bool goal_frame = env.observation == hybrid::ObservationType::kEgocentric;
  const double h = env.max_horizontal_speed_mps;
  const double low = env.min_vertical_speed_mps,
               half_span = 0.5 * (env.max_vertical_speed_mps - low);
  const std::string velocity =
      "v_x = " + core::FormatNumber(h) + " a_x, v_y = " + core::FormatNumber(h) +
      " a_y, v_z = " + core::FormatNumber(low) + " + " + core::FormatNumber(half_span) +
      " (a_z + 1) m/s, " +
      (goal_frame ? "in the goal-aligned frame (x toward the goal, turned about z; z up)"
                  : "in the world frame (z up)") +
      ", held " + core::FormatNumber(env.dt * env.action_repeat) + " s (" +
      std::to_string(env.action_repeat) + " physics steps of " + core::FormatNumber(env.dt) + " s)";
  description->metadata["uavnav.observation"] =
      observation + " (" + dims + " as UavNavEnv builds them, docs/architecture.md)";
  description->metadata["uavnav.action"] =
      "3 floats in [-1, 1], tanh of the policy mean; velocity command " + velocity;
  description->notes =
      "Observation: `" + observation + "`, " + dims +
      " exactly as UavNavEnv builds them (scaled and clipped there; the layout: "
      "docs/architecture.md and uavnav/hybrid/uav_nav_env.h). The model scales nothing itself.\n"
      "Action: 3 floats in [-1, 1], tanh of the policy mean. UavNavEnv flies it as the velocity "
      "command " +
      velocity + ". See docs/export.md.";
}

}  // namespace

void AddExportCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "export", "Write a checkpoint's policy as a policy-only file, an ONNX model or a C header");
  cmd->footer(
      "--format policy (default): the actor's weights and the checkpoint's metadata (the env\n"
      "settings it was trained with), no critics, target networks, optimiser moments or trainer\n"
      "state. eval --checkpoint and bench methods load it like a model and fly the same actions;\n"
      "train --resume cannot continue from it.\n"
      "--format onnx: the deterministic actor (observation -> tanh of the mean) as an ONNX model,\n"
      "opset 13 (Gemm, Relu, Tanh): input \"observation\" [batch, dim], output \"action\"\n"
      "[batch, 3].\n"
      "--format c: the same function as one C99 header: static const weight arrays and\n"
      "<name>_act(observation, action). Both carry the checkpoint's metadata and the action's\n"
      "meaning; docs/export.md has the details and how to run them.");
  struct Args {
    std::string checkpoint, out, format = "policy", name = policy::ExportDescription{}.name;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--checkpoint", a->checkpoint,
                  "A model.ckpt, best_model.ckpt or checkpoint.ckpt of uavnav train (or a .policy "
                  "file for onnx and c)")
      ->required();
  cmd->add_option("--out", a->out,
                  "The file to write (e.g. models/hybrid_sac.policy, navigator.onnx, navigator.h)")
      ->required();
  cmd->add_option("--format", a->format, "policy, onnx or c")->capture_default_str();
  cmd->add_option("--name", a->name,
                  "onnx and c: the model's name, a C identifier (the header's prefix: <name>_act, "
                  "<NAME>_ACTION_DIM; the ONNX graph name)")
      ->capture_default_str();
  cmd->callback([a] {
    const auto& formats = policy::ExportFormatNames();
    if (!formats.Contains(a->format)) {
      throw core::ConfigError("command line", "--format",
                              "must be " + formats.Choices() + ", got '" + a->format + "'");
    }
    const policy::ExportFormat format = formats.Parse(a->format);
    policy::ExportDescription description;
    description.name = a->name;
    if (format != policy::ExportFormat::kPolicy) {
      try {
        description.Validate();
      } catch (const core::ConfigError& e) {
        throw core::ConfigError("command line", "--name", e.detail());
      }
    }
    RequireOutputFolder("--out", a->out);
    if (format != policy::ExportFormat::kPolicy) {
      DescribeEnv(policy::ReadCheckpointInfo(a->checkpoint), &description);
    }
    policy::ExportActor(a->checkpoint, a->out, format, description);
    const auto before = std::filesystem::file_size(a->checkpoint);
    const auto after = std::filesystem::file_size(a->out);
    const std::string kind = format == policy::ExportFormat::kPolicy ? "" : a->format + ", ";
    std::printf("exported %s (%llu bytes) -> %s (%s%llu bytes, %.1f %%)\n", a->checkpoint.c_str(),
                static_cast<unsigned long long>(before), a->out.c_str(), kind.c_str(),
                static_cast<unsigned long long>(after), 100.0 * after / before);
  });
}

}  // namespace uavnav::apps
