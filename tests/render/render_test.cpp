// The GL backend and the writer, through OSMesa and OpenCV: pixel colours where known objects
// must appear, videos read back, the HUD, and reproducible frames. Labelled `osmesa` in ctest.
#include <gtest/gtest.h>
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
  // Each episode: one action of 0.25 s at 20 fps = 5 frames, then 0.5 s held = 10 frames.
  EXPECT_EQ(r.frames, 2 * (5 + 10));
  EXPECT_EQ(probe_video(r.path).frames, r.frames);
  EXPECT_EQ(std::distance(fs::directory_iterator(frames), fs::directory_iterator{}), r.frames);
}

std::string bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(Film, SameSeedGivesTheSameFrames) {
  const std::string a = temp("frames-b"), b = temp("frames-c");
  fs::remove_all(a);
  fs::remove_all(b);
  film_dst("b.mp4", a);
  film_dst("c.mp4", b);
  for (const char* f : {"frame-000000.png", "frame-000003.png", "frame-000017.png"})
    EXPECT_EQ(bytes((fs::path(a) / f).string()), bytes((fs::path(b) / f).string())) << f;
  // The agent moves between frames: the first frames of an action differ.
  EXPECT_NE(bytes((fs::path(a) / "frame-000000.png").string()),
            bytes((fs::path(a) / "frame-000003.png").string()));
}

}  // namespace
}  // namespace rpb::render
