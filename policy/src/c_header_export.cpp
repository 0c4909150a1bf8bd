// The C99 header of an ActorNetwork: weights as static const arrays, one inline function.
#include <cctype>
#include <cstdio>
#include <sstream>
#include <string>

#include "uavnav/policy/actor_export.h"

namespace uavnav::policy {
namespace {

// A float as a C literal that reads back as the same float: 9 significant digits are enough
// for every float (FLT_DECIMAL_DIG), and a '.' or exponent keeps it a floating literal.
std::string FloatLiteral(float value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.9g", static_cast<double>(value));
  std::string literal = text;
  if (literal.find_first_of(".e") == std::string::npos) literal += ".0";
  return literal + "f";
}

// `line` broken at blanks into lines of at most `width` characters where it can be; the
// continuation lines indented 4 more than the first.
std::string Wrapped(const std::string& line, size_t width) {
  const size_t first = line.find_first_not_of(' ');
  const size_t indent = first == std::string::npos ? 0 : first;
  std::string out, rest = line;
  while (rest.size() > width) {
    const size_t cut = rest.rfind(' ', width);
    const size_t next = cut == std::string::npos ? cut : rest.find_first_not_of(' ', cut);
    if (cut == std::string::npos || cut <= indent + 4 || next == std::string::npos) break;
    out += rest.substr(0, cut) + "\n";
    rest = std::string(indent + 4, ' ') + rest.substr(next);
  }
  return out + rest;
}

// `text` made safe inside a /* */ comment: no "*/" that would end it, no "/*" that -Wcomment
// reports, no control characters but newlines; lines wrapped to fit 100 columns, each starting
// with " * " (no trailing blanks).
std::string CommentBody(const std::string& text) {
  std::string safe;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const char next = i + 1 < text.size() ? text[i + 1] : '\0';
    if ((c == '*' && next == '/') || (c == '/' && next == '*')) {
      safe += c;
      safe += ' ';
    } else if (c != '\n' && std::iscntrl(static_cast<unsigned char>(c))) {
      safe += ' ';
    } else {
      safe += c;
    }
  }
  std::string out;
  std::istringstream lines(safe);
  for (std::string line; std::getline(lines, line);) {
    if (line.find_first_not_of(' ') == std::string::npos) {
      out += " *\n";
      continue;
    }
    std::istringstream wrapped(Wrapped(line, 96));
    for (std::string part; std::getline(wrapped, part);) {
      while (!part.empty() && part.back() == ' ') part.pop_back();
      out += part.empty() ? " *\n" : " * " + part + "\n";
    }
  }
  return out;
}

std::string Upper(std::string text) {
  for (char& c : text) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace

std::string CHeader(const ActorNetwork& actor, const ExportDescription& description) {
  description.Validate();
  actor.Validate();
  const std::string& name = description.name;
  const std::string macro = Upper(name);
  const int num_layers = static_cast<int>(actor.layers.size());
  const std::string obs_dim = std::to_string(actor.observation_dim());
  const std::string act_dim = std::to_string(actor.action_dim());

  std::string shape = obs_dim;
  for (int l = 0; l < num_layers; ++l) {
    shape += " -> " + std::to_string(actor.layers[l].weight.rows()) +
             (l + 1 < num_layers ? " (ReLU)" : " (tanh)");
  }
  std::string about = name + ".h: the deterministic policy of " + description.source +
                      ",\nwritten by `uavnav export --format c` (docs/export.md). C99 with no "
                      "dependency but <math.h>\n(tanh: link with -lm).\n\n  observation (" +
                      macro + "_OBSERVATION_DIM = " + obs_dim + " floats) -> action (" + macro +
                      "_ACTION_DIM = " + act_dim + " floats in [-1, 1])\n  layers: " + shape + "\n";
  if (!description.notes.empty()) about += "\n" + description.notes + "\n";
  if (!description.metadata.empty()) {
    about += "\nMetadata of the checkpoint and the export:\n";
    for (const auto& [key, value] : description.metadata)
      about += "  " + key + " = " + value + "\n";
  }
  if (about.back() == '\n') about.pop_back();

  std::string out = "/*\n" + CommentBody(about) + " */\n";
  out += "#ifndef " + macro + "_H_\n#define " + macro + "_H_\n\n#include <math.h>\n\n";
  out += "/* Observation floats " + name + "_act reads. */\n";
  out += "#define " + macro + "_OBSERVATION_DIM " + obs_dim + "\n";
  out += "/* Action floats " + name + "_act writes, each in [-1, 1]. */\n";
  out += "#define " + macro + "_ACTION_DIM " + act_dim + "\n";
  out += "\n/*\n"
         " * The layers sum in double: within 1e-5 of the library's float actions for every shipped\n"
         " * model (float sums in another order than the library's can be 2e-5 off on an actor\n"
         " * with large weights, docs/export.md). Where double is slow (a single-precision FPU),\n"
         " * define " + macro + "_FLOAT_SUMS before the include: float sums, tanhf.\n */\n";
  out += "#ifdef " + macro + "_FLOAT_SUMS\ntypedef float " + name + "_sum_t;\n#define " + macro +
         "_TANH tanhf\n#else\ntypedef double " + name + "_sum_t;\n#define " + macro +
         "_TANH tanh\n#endif\n";

  for (int l = 0; l < num_layers; ++l) {
    const ActorLayer& layer = actor.layers[l];
    const std::string prefix = name + "_layer" + std::to_string(l);
    const std::string rows = std::to_string(layer.weight.rows());
    const std::string cols = std::to_string(layer.weight.cols());
    out += "\n/* Layer " + std::to_string(l) + ": " + cols + " -> " + rows +
           (l + 1 < num_layers ? ", then ReLU" : ", then tanh") +
           "; weight[output][input]. */\nstatic const float " + prefix + "_weight[" + rows + "][" +
           cols + "] = {\n";
    for (Eigen::Index i = 0; i < layer.weight.rows(); ++i) {
      out += "  {";
      for (Eigen::Index j = 0; j < layer.weight.cols(); ++j) {
        out += (j == 0 ? "" : j % 8 == 0 ? ",\n   " : ", ") + FloatLiteral(layer.weight(i, j));
      }
      out += "},\n";
    }
    out += "};\nstatic const float " + prefix + "_bias[" + rows + "] = {\n  ";
    for (Eigen::Index i = 0; i < layer.bias.size(); ++i) {
      out += (i == 0 ? "" : i % 8 == 0 ? ",\n  " : ", ") + FloatLiteral(layer.bias(i));
    }
    out += "};\n";
  }

  out +=
      "\n/*\n * The action for one observation: tanh of the last layer, ReLU between the layers, "
      "in\n"
      " * " + name + "_sum_t (results agree with the library within rounding, docs/export.md).\n"
      " * Reentrant: no state, the intermediate layers live on the stack.\n */\n";
  out += "static inline void " + name + "_act(const float observation[" + macro +
         "_OBSERVATION_DIM],\n    float action[" + macro + "_ACTION_DIM]) {\n";
  for (int l = 0; l + 1 < num_layers; ++l) {
    out += "  " + name + "_sum_t hidden" + std::to_string(l) + "[" +
           std::to_string(actor.layers[l].weight.rows()) + "];\n";
  }
  out += "  int i, j;\n";
  for (int l = 0; l < num_layers; ++l) {
    const ActorLayer& layer = actor.layers[l];
    const std::string prefix = name + "_layer" + std::to_string(l);
    const std::string input = l == 0 ? "observation" : "hidden" + std::to_string(l - 1);
    const bool last = l + 1 == num_layers;
    out += "  for (i = 0; i < " + std::to_string(layer.weight.rows()) + "; ++i) {\n";
    out += "    " + name + "_sum_t sum = " + prefix + "_bias[i];\n";
    out += "    for (j = 0; j < " + std::to_string(layer.weight.cols()) + "; ++j) sum += (" + name +
           "_sum_t)" + prefix + "_weight[i][j] * " + input + "[j];\n";
    out += last ? "    action[i] = (float)" + macro + "_TANH(sum);\n"
                : "    hidden" + std::to_string(l) + "[i] = sum > 0 ? sum : 0;\n";
    out += "  }\n";
  }
  out += "}\n\n#endif /* " + macro + "_H_ */\n";
  return out;
}

}  // namespace uavnav::policy
