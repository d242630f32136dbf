// The main of a program made by opengeom_add_scene (cmake/OpengeomScene.cmake): the og command
// line with one scene, named for it where a command needs a scene:
//   my_scene                       the window (og run my_scene)
//   my_scene render --out x.png    og render my_scene --out x.png (also run, frame)
//   my_scene list | new | …        as og
#include <string>
#include <vector>

#include "og/app/command_line.h"
#include "og/core/installation.h"

int main(int argc, char** argv) {
  if (*OG_PREFIX) og::Installation::UsePrefix(OG_PREFIX);
  std::vector<char*> args(argv, argv + argc);
  static char run[] = "run";
  static char name[] = OG_SCENE_NAME;
  if (args.size() == 1) args.push_back(run);
  const std::string command = args[1];
  const bool takes_scene = command == "render" || command == "run" || command == "frame";
  if (takes_scene && (args.size() == 2 || args[2][0] == '-')) args.insert(args.begin() + 2, name);
  args.push_back(nullptr);
  return og::RunCommandLine(static_cast<int>(args.size()) - 1, args.data());
}
