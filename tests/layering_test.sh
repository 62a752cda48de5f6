#!/usr/bin/env bash
# The module layering of docs/library.md: Bullet only in physics/src, OSMesa and OpenCV only in
# render/, nothing in learning/ that includes physics or render, no Bullet in a public header, and
# no private dependency in a public header (the installed package does not carry them).
# Usage: layering_test.sh SOURCE_DIR
set -u
cd "$1" || exit 1
passed=0 failed=0
check() {  # check DESCRIPTION FILES...: passes when no file is listed
  local what=$1; shift
  if [ $# -eq 0 ]; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $what: $*"; fi
}
src_files() { find "$@" -type f \( -name '*.h' -o -name '*.cpp' -o -name '*.hpp' \) 2>/dev/null; }
bullet='#include *[<"](bt[A-Z]|btBullet|BulletCollision|BulletDynamics|LinearMath)'
check "Bullet outside physics/src" $(src_files worlds learning render apps physics/include | xargs -r grep -lE "$bullet")
check "OSMesa or OpenCV outside render" $(src_files physics worlds learning apps | xargs -r grep -lE '#include *[<"](GL/osmesa|GL/gl|opencv2)')
check "OSMesa outside render/src/gl_renderer.cpp" $(src_files render | grep -v 'render/src/gl_renderer.cpp$' | xargs -r grep -lE '#include *[<"]GL/')
check "OpenCV outside render/src/video.cpp" $(src_files render | grep -v 'render/src/video.cpp$' | xargs -r grep -lE '#include *[<"]opencv2')
check "learning includes physics or render" $(src_files learning | xargs -r grep -lE '#include *"rpb/(physics|render)/')
# The algorithms build on learner_interface.h, the factory (learner.h) on them: no loop.
check "an algorithm includes the learner factory" $(src_files learning | grep -E '/(rfpb|offline|ols|tlo|sql)\.(h|cpp)$' | xargs -r grep -lE '#include *"rpb/learning/learner\.h"')
check "worlds includes learning or render" $(src_files worlds | xargs -r grep -lE '#include *"rpb/(learning|render)/')
check "a public header includes a private dependency" $(src_files physics/include worlds/include learning/include render/include | xargs -r grep -lE '#include *[<"](fmt/|nlohmann/|CLI/)')
# rpb::runs holds JSON values in its headers (nlohmann_json is its public dependency), nothing else.
check "a runs header includes a private dependency" $(src_files runs/include | xargs -r grep -lE '#include *[<"](fmt/|CLI/)')
check "runs includes render" $(src_files runs | xargs -r grep -lE '#include *"rpb/render/')
check "a library or binding includes an apps header" $(src_files physics worlds learning render runs python tests | xargs -r grep -lE '#include *"[a-z_]+\.h"' | xargs -r grep -lE '#include *"(cli_options|scenario_options|output_record|command_error|[a-z]+_command)\.h"')
# The executable's sources are its own (docs/library.md): no build rule outside apps/ names one.
check "a build rule outside apps/ names an apps/ source" $(find . -path ./apps -prune -o -path './build*' -prune -o \( -name CMakeLists.txt -o -name '*.cmake' -o -name '*.cmake.in' \) -print | xargs -r grep -lE '(\}|\.\.)/apps/[A-Za-z0-9_./-]*\.(cpp|h)\b')
check "a public header includes physics" $(src_files worlds/include learning/include 2>/dev/null | xargs -r grep -lE '#include *"rpb/physics/')
# World knowledge is data (docs/worlds.md, "Adding a world"): no world's name appears as a string
# literal in code outside its own files (the source that defines it and its header) and the registry.
own=$(grep -rl 'define_world<' worlds/src | while read -r f; do b=$(basename "$f" .cpp); echo "$f"; echo "worlds/include/rpb/worlds/$b.h"; done)
names=$(for m in maps/*.map; do basename "$m" .map; done)
hits=()
for f in $(src_files worlds learning render apps python) $(find scripts python -name '*.py'); do
  case " $(echo $own) worlds/src/registry.cpp worlds/include/rpb/worlds/registry.h " in *" $f "*) continue ;; esac
  for n in $names; do grep -q "\"$n\"" "$f" && hits+=("$f:$n"); done
done
check "a world's name outside its own files and the registry" "${hits[@]}"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
