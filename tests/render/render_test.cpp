// The GL backend and the writer, through OSMesa and OpenCV: pixel colours where known objects
// must appear, videos read back, the HUD, and reproducible frames. Labelled `osmesa` in ctest.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "rpb/render/camera.h"
#include "rpb/render/draw_list.h"
#include "rpb/render/episode_video.h"
#include "rpb/render/renderer.h"
#include "rpb/render/video.h"
#include "rpb/worlds/map_file.h"
#include "rpb/worlds/rng.h"

namespace rpb::render {
namespace {

namespace fs = std::filesystem;

struct Rgb {
  int r, g, b;
};

Rgb at(const Image& image, const Eigen::Vector2d& p) {
  const std::uint8_t* px = image.pixel(static_cast<int>(p.x()), static_cast<int>(p.y()));
  return {px[0], px[1], px[2]};
}

// A folder of this process's own: ctest runs these tests in parallel processes.
std::string temp(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("rpb-render-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::create_directories(dir, ec);
  return (dir / name).string();
}

TEST(Renderer, AgentFireAndWallAppearWhereTheCameraProjectsThem) {
  // Agent at (0,0) top-left, a fire at (0,2), the outer wall around; rows 0 and 1 of a 3 x 3 map.
  const Layout layout = parse_map("world sar\nmap\nS.F\n...\n..V\nend\n", "known");
  auto world = make_world({.name = "sar", .backend = Backend::kGrid, .layout = layout, .fixed_start = true});
  world->reset(1);
  const DrawList list = extract_draw_list(world->snapshot());
  Renderer renderer(320, 240, 3, 3);
  EXPECT_NE(renderer.gl_renderer(), "");
  const Camera cam = frame_world(3, 3, 320, 240);
  const Image& image = renderer.draw(list, cam);
  // The agent: a blue sphere centred at (0, 2, 0.3).
  const Rgb agent = at(image, cam.project(0, 2, 0.3));
  EXPECT_GT(agent.b, 150);
  EXPECT_GT(agent.b, agent.r + 80);
  // The fire: an orange-red cylinder at (2, 2), its top at 0.8 m.
  const Rgb fire = at(image, cam.project(2, 2, 0.6));
  EXPECT_GT(fire.r, 150);
  EXPECT_LT(fire.b, 60);
  EXPECT_GT(fire.r, fire.g + 80);
  // The south wall's top face, grey.
  const Rgb wall = at(image, cam.project(1, -1, 1.0));
  EXPECT_NEAR(wall.r, wall.b, 20);
  EXPECT_NEAR(wall.r, wall.g, 20);
  EXPECT_GT(wall.r, 40);
  // An empty cell: sandy ground, red above blue.
  const Rgb ground = at(image, cam.project(1, 1, 0));
  EXPECT_GT(ground.r, ground.b + 10);
  EXPECT_GT(ground.r, 150);
}

TEST(Renderer, RejectsImpossibleFrameSizes) {
  EXPECT_THROW(Renderer(7, 240, 3, 3), RenderError);
  EXPECT_THROW(Renderer(641, 480, 3, 3), RenderError);
}

Image solid(int w, int h, std::uint8_t v) {
  return Image{
      .width = w, .height = h, .rgb = std::vector<std::uint8_t>(static_cast<std::size_t>(w * h * 3), v)};
}

TEST(Hud, TextIsDrawnInTheTopBand) {
  Image image = solid(320, 240, 128);
  draw_hud(image, {.lines = {"sar | rpb | episode 1/1 | step 3"}});
  int bright = 0, changed_below = 0;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 320; ++x) bright += image.pixel(x, y)[0] > 200;
  for (int y = 60; y < 240; ++y)
    for (int x = 0; x < 320; ++x) changed_below += image.pixel(x, y)[0] != 128;
  EXPECT_GT(bright, 100);  // white glyphs
  EXPECT_EQ(changed_below, 0);
}

// A panel of a four-way comparison at 1280x720 is 320 px wide: a HUD line longer than that is
// drawn smaller, whole, from the left margin to the right one, not cut off at the edge.
TEST(Hud, ALineWiderThanThePanelIsDrawnSmallerToFit) {
  Image image = solid(320, 720, 128);
  draw_hud(image, {.lines = {std::string(60, 'M')}});  // a glyph with strokes at both sides, 60 times
  auto bright_in = [&](int x0, int x1) {
    int n = 0;
    for (int y = 0; y < 40; ++y)
      for (int x = x0; x < x1; ++x) n += image.pixel(x, y)[0] > 200;
    return n;
  };
  EXPECT_EQ(bright_in(320 - 6, 320), 0);  // nothing runs off the right edge
  EXPECT_GT(bright_in(240, 312), 20);     // the line reaches across the panel
  EXPECT_GT(bright_in(0, 80), 20);
}

TEST(VideoWriter, WritesAnMp4ThatReadsBackWithItsFramesAndSize) {
  const std::string path = temp("solid.mp4");
  VideoWriter writer(path, 320, 240, 25);
  for (int i = 0; i < 40; ++i) writer.write(solid(320, 240, static_cast<std::uint8_t>(i * 5)));
  writer.close();
  EXPECT_EQ(writer.codec(), "avc1");
  const VideoInfo info = probe_video(writer.path());
  EXPECT_EQ(info.frames, 40);
  EXPECT_EQ(info.width, 320);
  EXPECT_EQ(info.height, 240);
  EXPECT_NEAR(info.fps, 25, 0.01);
}

TEST(VideoWriter, AviIsMotionJpeg) {
  VideoWriter writer(temp("solid.avi"), 160, 120, 10);
  for (int i = 0; i < 5; ++i) writer.write(solid(160, 120, 40));
  writer.close();
  EXPECT_EQ(writer.codec(), "MJPG");
  EXPECT_EQ(probe_video(writer.path()).frames, 5);
}

TEST(VideoWriter, WrongFramesAndUnwritablePathsAreErrorsThatLeaveNothing) {
  EXPECT_THROW(VideoWriter(temp("no/such/folder/x.mp4"), 160, 120, 10), VideoError);
  EXPECT_THROW(VideoWriter(temp("x.mkv"), 160, 120, 10), VideoError);
  const std::string path = temp("wrong.mp4");
  {
    VideoWriter writer(path, 160, 120, 10);
    EXPECT_THROW(writer.write(solid(320, 240, 0)), VideoError);
  }  // destroyed unclosed
  EXPECT_FALSE(fs::exists(path));
  for (const auto& entry : fs::directory_iterator(fs::path(path).parent_path()))
    EXPECT_EQ(entry.path().filename().string().find(".wrong.partial"), std::string::npos) << entry.path();
}

// A writer killed on the way leaves its temporary (`.NAME.partial-PID.mp4`) beside the video: the
// next writer of that video removes it, and leaves a running process's (here the parent's) alone.
TEST(VideoWriter, TheNextWriterRemovesAKilledWritersTemporary) {
  const std::string path = temp("killed.mp4");
  const fs::path dir = fs::path(path).parent_path();
  // A process that has ended: a child that exited at once.
  const pid_t ended = ::fork();
  if (ended == 0) ::_exit(0);
  ASSERT_GT(ended, 0);
  int status = 0;
  ::waitpid(ended, &status, 0);
  const fs::path stale = dir / (".killed.partial-" + std::to_string(ended) + ".mp4");
  const fs::path live = dir / (".killed.partial-" + std::to_string(::getppid()) + ".mp4");
  const fs::path other = dir / (".killed-not.partial-" + std::to_string(ended) + ".mp4");
  for (const fs::path& p : {stale, live, other}) std::ofstream(p) << "half";
  VideoWriter writer(path, 160, 120, 10);
  writer.write(solid(160, 120, 40));
  writer.close();
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(other));
  for (const fs::path& p : {live, other}) fs::remove(p);
}

VideoResult film_dst(const std::string& name, const std::string& frames) {
  auto world = make_world({.name = "dst", .backend = Backend::kBullet});
  // Straight down the first column: one step to the treasure of value 1.
  const EpisodeJob job{.policy = [](int, Rng&) { return static_cast<int>(kSouth); },
                       .algorithm = "scripted",
                       .preference = Vector{{0.5, 0.5}},
                       .episodes = 2,
                       .seed = 3};
  return film(*world, job, {.width = 320, .height = 240, .fps = 20, .out = temp(name), .frames_dir = frames});
}

TEST(Film, FramesFollowTheSimulationClock) {
  const std::string frames = temp("frames-a");
  fs::remove_all(frames);
  const VideoResult r = film_dst("dst.mp4", frames);
  // Each episode: one action of 0.25 s at 20 fps = 5 frames, then 1.5 s held = 30 frames.
  EXPECT_EQ(r.frames, 2 * (5 + 30));
  EXPECT_EQ(probe_video(r.path).frames, r.frames);
  EXPECT_EQ(std::distance(fs::directory_iterator(frames), fs::directory_iterator{}), r.frames);
}

std::string bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Seen from above, a treasure's value plate sits on the cell beyond it on the screen, so that
// every chest shows: the upper half of each chest on the screen is the chest's gold, not a dark plate
// (with the plates centred over the chests, 7 of the 10 were hidden).
TEST(Film, TopViewLabelsLeaveTheChestsInSight) {
  auto world = make_world({.name = "dst", .backend = Backend::kGrid});
  const std::string frames = temp("frames-top");
  fs::remove_all(frames);
  const EpisodeJob job{.policy = [](int, Rng&) { return static_cast<int>(kEast); },
                       .algorithm = "scripted",
                       .preference = Vector{{0.5, 0.5}},
                       .episodes = 1,
                       .seed = 3};
  film(*world, job,
       {.width = 640,
        .height = 480,
        .fps = 4,
        .out = temp("top.mp4"),
        .frames_dir = frames,
        .view = View::kTop});
  world->reset(3);
  const Snapshot snap = world->snapshot();
  const DrawList list = extract_draw_list(snap);
  const Camera cam = top_view(list.rows, list.cols, 640, 480, hud_band_height(480, 5) / 480.0);
  // Three steps east: the agent has left the cell above the first chest, where its label goes.
  const Image first = read_png((fs::path(frames) / "frame-000003.png").string());
  int chests = 0;
  for (const Body& b : snap.bodies) {
    if (b.kind != BodyKind::kTreasure) continue;
    ++chests;
    // A point of the chest's upper half on the screen (a fifth of a cell up from its centre).
    Eigen::Vector2d p = cam.project(b.x, b.y - 0.2, 0.3);
    if (const Eigen::Vector2d q = cam.project(b.x, b.y + 0.2, 0.3); q.y() < p.y()) p = q;
    const Rgb c = at(first, p);
    EXPECT_TRUE(c.r > 150 && c.g > 90 && c.b < 100)
        << "treasure " << b.value << ": " << c.r << "," << c.g << "," << c.b;
  }
  EXPECT_EQ(chests, 10);
}

TEST(Film, SameSeedGivesTheSameFrames) {
  const std::string a = temp("frames-b"), b = temp("frames-c");
  fs::remove_all(a);
  fs::remove_all(b);
  film_dst("b.mp4", a);
  film_dst("c.mp4", b);
  for (const char* f : {"frame-000000.png", "frame-000003.png", "frame-000037.png"})
    EXPECT_EQ(bytes((fs::path(a) / f).string()), bytes((fs::path(b) / f).string())) << f;
  // The agent moves between frames: the first frames of an action differ.
  EXPECT_NE(bytes((fs::path(a) / "frame-000000.png").string()),
            bytes((fs::path(a) / "frame-000003.png").string()));
}

// A hand-made scene: unlit (glowing) pure red box on a pure blue floor with blue lines.
DrawList red_box_on_blue(double yaw) {
  DrawList list{.rows = 5, .cols = 5, .ground = {0, 0, 1}, .grid_lines = {0, 0, 1}};
  list.items.push_back({.shape = Shape::kBox,
                        .kind = BodyKind::kObstacle,
                        .x = 2,
                        .y = 2,
                        .z = 0.25,
                        .sx = 1.5,
                        .sy = 1.5,
                        .sz = 0.5,
                        .yaw = yaw,
                        .colour = {1, 0, 0},
                        .top = {1, 0, 0},
                        .glow = 1});
  return list;
}

int mixed_pixels(const Image& image) {
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      n += p[0] > 25 && p[0] < 230 && p[2] > 25 && p[1] < 12;  // part red box, part blue floor (no green)
    }
  return n;
}

// Still boxes and cylinders, the agent (a moving sphere, outlined) passing among them (its shadow
// falls on the ground and on them), a still cylinder see-through for three frames (it hides the
// agent) and opaque again, then a still box taken away: frames drawn with what the last ones kept
// (the still casters' depth, the background) have the very bytes of frames drawn whole, with and
// without multisampling, from the oblique and the top view.
TEST(Renderer, WhatIsKeptBetweenFramesChangesNoPixel) {
  DrawList still{.rows = 6, .cols = 6, .ground = {0.8f, 0.8f, 0.7f}, .grid_lines = {0.4f, 0.4f, 0.4f}};
  for (int i = 0; i < 4; ++i)
    still.items.push_back({.shape = i % 2 ? Shape::kCylinder : Shape::kBox,
                           .x = 1.0 + i,
                           .y = 2.5,
                           .z = 0.5,
                           .sz = 1.0,
                           .colour = {0.6f, 0.4f, 0.2f},
                           .top = {0.7f, 0.5f, 0.3f}});
  std::vector<DrawList> frames;
  for (int k = 0; k < 8; ++k) {
    DrawList f = still;
    if (k >= 3 && k <= 5) f.items[2].alpha = 0.35f;  // see-through, then opaque again
    if (k >= 6) f.items.erase(f.items.begin() + 1);  // a still body gone: what was kept is redrawn
    f.items.push_back({.shape = Shape::kSphere,
                       .kind = BodyKind::kAgent,
                       .x = 0.5 + 0.6 * k,
                       .y = 3.2,
                       .z = 0.4,
                       .sx = 0.8,
                       .sy = 0.8,
                       .sz = 0.8,
                       .colour = {0.1f, 0.3f, 0.9f},
                       .top = {0.1f, 0.3f, 0.9f},
                       .agent = true,
                       .moving = true});
    frames.push_back(f);
    if (k == 2) frames.push_back(f);  // a frame the same as the last
  }
  for (const int samples : {1, 4})
    for (const bool top : {false, true}) {
      const Camera cam = top ? top_view(6, 6, 320, 240) : frame_world(6, 6, 320, 240);
      Renderer kept(320, 240, 6, 6, {.samples = samples}),
          whole(320, 240, 6, 6, {.samples = samples, .reuse = false});
      for (std::size_t k = 0; k < frames.size(); ++k) {
        const std::vector<std::uint8_t> a = kept.draw(frames[k], cam).rgb;
        EXPECT_EQ(a, whole.draw(frames[k], cam).rgb)
            << "frame " << k << ", " << samples << " samples, top " << top;
      }
    }
}

TEST(Renderer, MultisamplingGivesEdgesIntermediateColours) {
  const DrawList list = red_box_on_blue(30);
  const Camera cam = top_view(5, 5, 320, 240);
  Renderer plain(320, 240, 5, 5, {.samples = 1});
  const int hard = mixed_pixels(plain.draw(list, cam));
  Renderer smooth(320, 240, 5, 5, {.samples = 4});
  EXPECT_EQ(smooth.samples(), 4);
  const int soft = mixed_pixels(smooth.draw(list, cam));
  // Without multisampling a pixel is box or floor; with it, the tilted edges blend (their
  // length is about 4 x 1.5 m x 38 px/m = 230 px, about half of them partly covered).
  EXPECT_EQ(hard, 0);
  EXPECT_GT(soft, 100);
}

TEST(Renderer, TheLightCastsShadowsAwayFromIt) {
  // A 1 m tall box at (2, 2) under the light from kLightDirection: the floor 0.9 m along the
  // light's path beyond the box (at height 0.9 m of the box, the ray lands past its footprint)
  // is in shadow; the same distance on the lit side is not.
  DrawList list{.rows = 5, .cols = 5, .ground = {0.8f, 0.8f, 0.8f}, .grid_lines = {0.8f, 0.8f, 0.8f}};
  list.items.push_back({.shape = Shape::kBox,
                        .x = 2,
                        .y = 2,
                        .z = 0.5,
                        .sx = 0.6,
                        .sy = 0.6,
                        .sz = 1,
                        .colour = {1, 0, 0},
                        .top = {1, 0, 0}});
  const double lx = kLightDirection[0] / kLightDirection[2], ly = kLightDirection[1] / kLightDirection[2];
  const double h = 0.9;
  const Camera cam = top_view(5, 5, 320, 240);
  Renderer renderer(320, 240, 5, 5);
  const Image& image = renderer.draw(list, cam);
  const Rgb shadow = at(image, cam.project(2 - lx * h, 2 - ly * h, 0));
  const Rgb lit = at(image, cam.project(2 + lx * h, 2 + ly * h, 0));
  EXPECT_LT(shadow.r + 40, lit.r);
  EXPECT_NEAR(shadow.r, shadow.b, 3);  // the floor, darker, not the box
  Renderer flat(320, 240, 5, 5, {.shadows = false});
  const Image& unshadowed = flat.draw(list, cam);
  EXPECT_NEAR(at(unshadowed, cam.project(2 - lx * h, 2 - ly * h, 0)).r, lit.r, 3);
}

TEST(Renderer, TopsAreShadedUnlikeSides) {
  // The DST rock (drawn as walls): its top face and its south face differ in colour and brightness.
  auto world = make_world({.name = "dst", .backend = Backend::kGrid});
  world->reset(1);
  DrawList list = extract_draw_list(world->snapshot());
  const Camera cam = frame_world(list.rows, list.cols, 640, 480);
  Renderer renderer(640, 480, list.rows, list.cols);
  const Image& image = renderer.draw(list, cam);
  // The wall box south of cell (x = 4, y = -1): its top at z = its height, its south face below.
  const DrawItem* wall = nullptr;
  for (const DrawItem& it : list.items)
    if (it.kind == BodyKind::kWall && it.sx > 5) wall = &it;  // the south wall, one long box
  ASSERT_NE(wall, nullptr);
  const Rgb top = at(image, cam.project(wall->x, wall->y, wall->z + wall->sz / 2));
  const Rgb side = at(image, cam.project(wall->x, wall->y - wall->sy / 2, wall->z));
  EXPECT_GT(std::abs(top.r - side.r) + std::abs(top.g - side.g) + std::abs(top.b - side.b), 60);
}

TEST(Renderer, TheAgentIsVisibleInEveryFrameOfAnEpisode) {
  // A random walk in SAR, among its 1 m obstacles, fires and victims, from the oblique camera:
  // the agent's blue or its outline shows within its projected radius in every frame.
  auto world = make_world({.name = "sar", .backend = Backend::kGrid});
  world->reset(5);
  const Layout& layout = world->layout();
  const Camera cam = frame_world(layout.rows, layout.cols, 320, 240, 0.2);
  Renderer renderer(320, 240, layout.rows, layout.cols);
  Rng rng(9);
  int frames = 0;
  for (bool done = false; !done && frames < 300; ++frames) {
    DrawList list = extract_draw_list(world->snapshot());
    mark_occluders(
        list, [&](double x, double y, double z) { return cam.project(x, y, z); }, cam.eye);
    const DrawItem* agent = find_agent(list);
    ASSERT_NE(agent, nullptr);
    const Image& image = renderer.draw(list, cam);
    const Eigen::Vector2d c = cam.project(agent->x, agent->y, agent->z);
    const double r = (cam.project(agent->x + 0.4, agent->y, agent->z) - c).norm();
    int seen = 0;
    for (int y = static_cast<int>(c.y() - r); y <= static_cast<int>(c.y() + r); ++y)
      for (int x = static_cast<int>(c.x() - r); x <= static_cast<int>(c.x() + r); ++x) {
        if (x < 0 || y < 0 || x >= 320 || y >= 240) continue;
        const std::uint8_t* p = image.pixel(x, y);
        const bool blue = p[2] > 120 && p[2] > p[0] + 60;
        const bool outline = p[0] > 220 && p[1] > 220 && p[2] > 90 && p[2] < 200;
        seen += blue || outline;
      }
    EXPECT_GT(seen, 12) << "frame " << frames;
    const StepResult step = world->step(static_cast<int>(rng.below(4)));
    done = step.terminated || step.truncated;
  }
  EXPECT_GT(frames, 10);
}

TEST(Hud, LabelsNeverOverlapAndStayInTheFrame) {
  // The DST treasures' values from the oblique camera, where they crowd; plus the agent's box.
  auto world = make_world({.name = "dst", .backend = Backend::kGrid});
  world->reset(1);
  const DrawList list = extract_draw_list(world->snapshot());
  for (const auto& [w, h] : {std::pair{640, 480}, std::pair{320, 240}, std::pair{1280, 720}}) {
    const Camera cam = frame_world(list.rows, list.cols, w, h, 0.2);
    std::vector<PixelLabel> labels;
    for (const SceneLabel& l : list.labels) {
      const Eigen::Vector2d p = cam.project(l.x, l.y, l.z);
      labels.push_back({l.text, static_cast<int>(p.x()), static_cast<int>(p.y())});
    }
    const Eigen::Vector2d a = cam.project(0, 10, 0.3);
    const std::vector<PixelBox> avoid = {{static_cast<int>(a.x()) - 10, static_cast<int>(a.y()) - 10,
                                          static_cast<int>(a.x()) + 10, static_cast<int>(a.y()) + 10}};
    const std::vector<PixelBox> boxes = place_labels(labels, avoid, w, h, 5);
    ASSERT_EQ(boxes.size(), labels.size());
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      EXPECT_GE(boxes[i].x0, 0);
      EXPECT_LE(boxes[i].x1, w);
      EXPECT_GE(boxes[i].y0, hud_band_height(h, 5));
      EXPECT_LE(boxes[i].y1, h);
      EXPECT_FALSE(boxes[i].overlaps(avoid[0])) << labels[i].text;
      for (std::size_t j = i + 1; j < boxes.size(); ++j)
        EXPECT_FALSE(boxes[i].overlaps(boxes[j]))
            << labels[i].text << " and " << labels[j].text << " at " << w;
    }
  }
}

// The follow view sees part of the world: a treasure off the frame, or well under the HUD's band,
// has no plate (pushed into the frame, it floated over bare rock); one in the picture has its plate.
TEST(Hud, ALabelAnchoredOutOfThePictureHasNoPlate) {
  const int band = hud_band_height(480, 5);
  const std::vector<PixelLabel> labels = {
      {"74", -5, 300}, {"124", 640, 300}, {"50", 300, 480}, {"24", 300, band - 40}, {"8", 300, 300}};
  const std::vector<PixelBox> boxes = place_labels(labels, {}, 640, 480, 5);
  ASSERT_EQ(boxes.size(), labels.size());
  for (std::size_t i = 0; i + 1 < boxes.size(); ++i)
    EXPECT_TRUE(boxes[i].x0 == boxes[i].x1 && boxes[i].y0 == boxes[i].y1) << labels[i].text;
  const PixelBox& in = boxes.back();
  EXPECT_GT(in.x1 - in.x0, 5);
  EXPECT_GE(in.y0, band);
  EXPECT_LE(in.y1, 301);  // above its anchor
  Image image = solid(640, 480, 128);
  draw_hud(image, {.labels = {labels[0], labels[1], labels[2]}});
  int changed = 0;
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x) changed += image.pixel(x, y)[0] != 128;
  EXPECT_EQ(changed, 0);
}

TEST(Hud, AnAttackFlashesTheFrameEdge) {
  Image image = solid(320, 240, 128);
  draw_hud(image, {.flash = 1.0f});
  const std::uint8_t* edge = image.pixel(1, 120);
  EXPECT_GT(edge[0], 180);
  EXPECT_LT(edge[1], 80);
  EXPECT_EQ(image.pixel(160, 120)[0], 128);  // the middle untouched
}

TEST(Film, SideBySidePanelsShareOneVideoAndOneClock) {
  // Two scripted policies on DST: straight south (1 action) and east then south (2+ actions).
  auto a = make_world({.name = "dst", .backend = Backend::kGrid});
  auto b = make_world({.name = "dst", .backend = Backend::kGrid});
  const EpisodeJob south{.policy = [](int, Rng&) { return static_cast<int>(kSouth); },
                         .preference = Vector{{0.5, 0.5}},
                         .seed = 3};
  int calls = 0;
  const EpisodeJob east_then_south{
      .policy = [&calls](int, Rng&) { return static_cast<int>(calls++ == 0 ? kEast : kSouth); },
      .preference = Vector{{0.5, 0.5}},
      .seed = 3};
  const VideoResult r = film_side_by_side({a.get(), b.get()}, {south, east_then_south},
                                          {.width = 640, .height = 240, .fps = 20, .out = temp("pair.mp4")});
  EXPECT_EQ(r.width, 640);
  const VideoInfo info = probe_video(r.path);
  EXPECT_EQ(info.width, 640);
  EXPECT_EQ(info.height, 240);
  // The longer panel sets the length: (1, 0) east, then south down column 1 to its treasure at
  // row 2 (value 2): 3 actions = 15 frames, then 1.5 s held = 30.
  EXPECT_EQ(info.frames, 15 + 30);
}

}  // namespace
}  // namespace rpb::render
