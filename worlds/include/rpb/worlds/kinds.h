// The kinds of objects and bodies, as data: one table says, for each kind, its map character, its
// name, whether it is a goal the agent must be able to reach, whether it may patrol, whether it
// carries a value, the body it becomes in a scene, and how that body looks in each status.
// Map parsing, validation, scene snapshots and the renderer all read this table; nothing else
// switches over kinds. docs/worlds.md lists the kinds; docs/rendering.md their looks.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "rpb/worlds/layout.h"

namespace rpb {

/// The kinds of bodies a scene snapshot holds: the item kinds, and the structure around them.
enum class BodyKind : std::uint8_t {
  kWall,
  kObstacle,
  kFire,
  kVictim,
  kTreasure,
  kGold,
  kGem,
  kEnemy,
  kHome,
  kAgent,
  kDebris,  ///< A rolling debris body of the force dynamics (sized by the snapshot).
};

/// The state of a body that changes during an episode.
enum class BodyStatus : std::uint8_t { kPresent, kRescued, kDead, kTaken };

/// The number of BodyStatus values.
inline constexpr int kBodyStatusCount = 4;

/// The unit shapes a renderer draws, centred at the origin (a cone's apex points up).
enum class Shape : std::uint8_t { kBox, kSphere, kCylinder, kCone };

/// The number of Shape values.
inline constexpr int kShapeCount = 4;

/// A colour, each channel in [0, 1].
struct Rgb {
  float r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

/// One more piece of a look, drawn with the body: a unit shape of full size (sx, sy, sz) metres
/// whose centre sits (x, y, z) metres from the body's footing (its x, y on the floor; for a look
/// `on_agent`, from the agent's centre), turned `yaw` degrees about the vertical after being
/// tipped `tilt` degrees about its own x axis (90: a standing cylinder lies along y).
struct Part {
  Shape shape = Shape::kBox;
  double sx = 1, sy = 1, sz = 1;
  double x = 0, y = 0, z = 0.5;
  double yaw = 0, tilt = 0;
  Rgb colour;
  float glow = 0;  ///< 0: lit by the scene's light; 1: its own colour, unlit (flames, markers).
};

/// How a body is drawn: its shape, its full size along x, y, z and the height of its centre
/// (metres), and its colour. A body `sized_by_body` takes its size and height from the snapshot
/// (walls, obstacles, the agent); a hidden look is not drawn (a resource being carried, when the
/// look says nothing else). The optional fields say more where a plain shape reads badly.
struct Look {
  Shape shape = Shape::kBox;
  double sx = 1, sy = 1, sz = 1;
  double z = 0.5;
  Rgb colour;
  bool sized_by_body = false;
  bool hidden = false;
  std::optional<Rgb> top;       ///< The colour of its upward faces, when unlike its sides.
  double height = 0;            ///< When > 0: the drawn height of a body sized by the snapshot, metres.
  double yaw = 0, tilt = 0;     ///< Its main shape's turn and tip, degrees (as Part's).
  float glow = 0;               ///< As Part's.
  std::span<const Part> parts;  ///< Further pieces drawn with it.
  bool on_agent = false;        ///< Drawn riding on the agent (a carried resource): parts from its centre.
};

/// One kind of object a map can hold.
struct KindInfo {
  ItemKind kind;
  char symbol;                               ///< Its character in map files.
  std::string_view name;                     ///< Its name in messages and docs.
  std::string_view plural;                   ///< Its name's plural.
  bool goal;                                 ///< The agent must be able to reach it (a map check).
  bool may_patrol;                           ///< It may follow a patrol path.
  bool has_value;                            ///< It carries a value (`value=V` in maps), shown as a label.
  BodyKind body;                             ///< The body it becomes in a scene.
  std::array<Look, kBodyStatusCount> looks;  ///< Its look in each status.
  std::optional<Look> zone;                  ///< A flat zone drawn under it (an enemy's).
  /// What each status is called where a HUD counts them ("waiting", "rescued", "dead",
  /// "carried"); empty where the status says nothing worth showing.
  std::array<std::string_view, kBodyStatusCount> status_words{};
};

/// Every kind, in ItemKind order.
std::span<const KindInfo> item_kinds();

/// The entry of `kind`.
const KindInfo& kind_info(ItemKind kind);

/// The kind whose map character is `symbol`, or nullptr.
const KindInfo* kind_of_symbol(char symbol);

/// The item kind whose bodies are `body`, or nullptr for a structural body (wall, obstacle,
/// home, agent).
const KindInfo* kind_of_body(BodyKind body);

/// The look of a body of `kind` in `status`: an item's from its kind, a structure's from the
/// structures' table. A world may recolour its walls and the ground (WorldLook, registry.h).
Look body_look(BodyKind kind, BodyStatus status);

}  // namespace rpb
