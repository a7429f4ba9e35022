// The settings parsers on any text: the first byte picks a table (the scene's settings, a
// mesh's, a style's, a style choice's, a key's, or the whole command line), the second a
// row; the rest is the value (for the command line: arguments, one per line). An
// InputError is the answer to bad input; anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cli/options.h"
#include "core/errors.h"
#include "scene/settings.h"

using namespace inkline;

namespace {

[[noreturn]] void complain(const std::string& what) { throw InputError(what); }

template <class T>
void set_one(const std::vector<Setting<T>>& table, uint8_t row, const std::string& text) {
  if (table.empty()) return;
  const Setting<T>& s = table[row % table.size()];
  if (!s.set) return;  // custom rows are read by their element's reader
  T target{};
  s.set(target, text, complain);
  if (s.show) s.show(target);
}

void command_line(const std::string& text) {
  std::vector<std::string> args{"inkline"};
  std::string arg;
  for (char c : text) {
    if (c == '\n') args.push_back(arg), arg.clear();
    else arg += c;
  }
  args.push_back(arg);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  const CliCommand cmd = parse_command_line(int(argv.size()), argv.data());
  if (cmd.kind != CliCommand::Kind::Render) return;
  Scene scene;
  scene.source = "fuzz.off";
  apply_settings(cmd.render, scene);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 2) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 2, size - 2);
  try {
    switch (data[0] % 6) {
      case 0: set_one(scene_settings(), data[1], text); break;
      case 1: set_one(mesh_settings(), data[1], text); break;
      case 2: set_one(style_settings(), data[1], text); break;
      case 3: set_one(style_choice_settings(), data[1], text); break;
      case 4: set_one(key_settings(), data[1], text); break;
      default: command_line(text); break;
    }
  } catch (const InputError&) {
  }
  return 0;
}
