// The typed document's one gate (scene/validate.h): what the scene reader refuses, a scene
// built in code is refused for too, by the same check with the same key path and message,
// whether it is validated alone, read back from its own file, or handed to the engine; and
// the error's context (file, placement, key, frame) is data that mirror expansion and the
// animation's frames renumber as fields.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "animate/evaluate.h"
#include "core/error.h"
#include "io/scene_json.h"
#include "pattern/svg_pattern.h"
#include "scene/engine.h"
#include "scene/mirror.h"
#include "scene/scene_cutter.h"
#include "scene/validate.h"
#include "surface/primitives.h"

using namespace jz;

namespace {

const surface::Mesh& grid() {
  static const surface::Mesh g = surface::makeGrid(40, 2.0);
  return g;
}

// The grid's surface point nearest (x, y).
scene::SurfaceAnchor at(double x, double y) { return scene::closestSurfacePoint(grid(), Vec3(x, y, 0)); }

scene::Anchor surfacePoint(double x, double y) {
  scene::Anchor a;
  a.surface = at(x, y);
  return a;
}

// A valid document: an eye on the grid, anchored on a surface point.
scene::Scene validDoc() {
  scene::Scene s;
  s.meshPath = "grid.obj";
  s.camera = Camera::framing(grid().bounds(), {0, 0, 1}, 640, 480);
  scene::Placement p;
  p.pattern = "eye1";
  p.scale = 0.2;
  p.anchor.surface = at(0.3, 0.2);
  s.placements = {p};
  return s;
}

std::vector<scene::SurfaceAnchor> anchorsOf(const scene::Scene& s) {
  std::vector<scene::SurfaceAnchor> out;
  for (const auto& p : s.placements) out.push_back(p.anchor.surface ? *p.anchor.surface : at(0.3, 0.2));
  return out;
}

template <typename F>
Error errorOf(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e;
  }
  return Error(ErrorCode::Internal, "(no error)");
}

struct Case {
  const char* key;  // the key below the placement
  std::function<void(scene::Placement&)> edit;
};

// Values a scene file cannot hold, made in code. Each is written as the file would spell it
// (io::sceneToJson), so the reader sees the same value.
std::vector<Case> badValues() {
  return {
      {"scale", [](scene::Placement& p) { p.scale = 0; }},
      {"scale", [](scene::Placement& p) { p.scale = -1; }},
      {"region.k", [](scene::Placement& p) { p.region.k = 0; }},
      {"region.k", [](scene::Placement& p) { p.region.k = 11; }},
      {"pattern", [](scene::Placement& p) { p.pattern = "eye3"; }},
      {"params.l_e", [](scene::Placement& p) { p.params["l_e"] = 5; }},
      {"params.bogus", [](scene::Placement& p) { p.params["bogus"] = 1; }},
      {"params.n", [](scene::Placement& p) { p.pattern = "circular", p.params["n"] = 7.5; }},
      {"svg", [](scene::Placement& p) { p.svg = "design.svg"; }},
      {"svg", [](scene::Placement& p) { p.pattern = pattern::kSvgPatternId; }},
      {"mirror.axis", [](scene::Placement& p) { p.mirror = scene::MirrorSpec{scene::MirrorPlaneKind::Principal, 3}; }},
      {"mirror.normal", [](scene::Placement& p) {
         p.mirror = scene::MirrorSpec{scene::MirrorPlaneKind::Given, 0, Vec3(0), Vec3(0)};
       }},
      {"anchor.barycentric", [](scene::Placement& p) { p.anchor.surface->bary = Vec3(0.5); }},
      {"anchor.pixel", [](scene::Placement& p) {
         p.anchor = {};
         p.anchor.pixel = scene::PixelAnchor{700, 10};  // the viewport is 640 x 480
       }},
      {"region.mode", [](scene::Placement& p) {  // an eye does not follow a curve
         p.region.mode = scene::RegionMode::Strip;
         p.region.width = 0.1;
         p.region.curve = {surfacePoint(0.2, 0.2), surfacePoint(0.5, 0.3)};
         p.anchor = p.region.curve.front();
       }},
      {"region.width", [](scene::Placement& p) {
         p.pattern = "free-line";
         p.region.mode = scene::RegionMode::Strip;
         p.region.curve = {surfacePoint(0.2, 0.2), surfacePoint(0.5, 0.3)};
         p.anchor = p.region.curve.front();
       }},
      {"region.curve", [](scene::Placement& p) {
         p.pattern = "free-line";
         p.region.mode = scene::RegionMode::Strip;
         p.region.width = 0.1;
         p.region.curve = {surfacePoint(0.2, 0.2)};
         p.anchor = p.region.curve.front();
       }},
      {"region.curve[1]", [](scene::Placement& p) {
         p.pattern = "free-line";
         p.region.mode = scene::RegionMode::Strip;
         p.region.width = 0.1;
         p.region.curve = {surfacePoint(0.2, 0.2), {}};
         p.region.curve[1].pixel = scene::PixelAnchor{10, 10};
         p.anchor = p.region.curve.front();
       }},
      {"points", [](scene::Placement& p) {
         p.pattern = "free-line";
         p.region.mode = scene::RegionMode::Strip;
         p.region.width = 0.1;
         p.region.curve = {surfacePoint(0.2, 0.2), surfacePoint(0.5, 0.3)};
         p.anchor = p.region.curve.front();
         p.points = {{0, 0}, {1, 0}};
       }},
      {"region.distance", [](scene::Placement& p) {
         p.pattern = "crescent-region";
         p.region.mode = scene::RegionMode::Boundary;
         p.region.boundary = {surfacePoint(0.1, 0.1), surfacePoint(0.6, 0.1), surfacePoint(0.4, 0.5)};
         p.region.distance = scene::RegionDistance::Geodesic;
       }},
  };
}

}  // namespace

TEST(Validate, PlacementsBuiltInCodeAreRefusedByTheChecksTheirFileIsRefusedBy) {
  for (const Case& c : badValues()) {
    scene::Scene doc = validDoc();
    c.edit(doc.placements[0]);
    const std::string path = std::string("placements[0].") + c.key;
    SCOPED_TRACE(path);
    // The document alone.
    const Error inCode = errorOf([&] { scene::validate(doc); });
    EXPECT_EQ(inCode.code(), ErrorCode::InvalidArgument) << inCode.what();
    EXPECT_EQ(inCode.context().keyPath(), path) << inCode.what();
    EXPECT_EQ(std::string(inCode.what()), path + ": " + inCode.message());
    // Its file: the same check, the same message, and the file's name.
    const Error inFile = errorOf([&] { (void)io::sceneFromJson(io::sceneToJson(doc), "t.json"); });
    EXPECT_EQ(inFile.context().keyPath(), path) << inFile.what();
    EXPECT_EQ(inFile.context().origin, "t.json");
    EXPECT_EQ(inFile.message(), inCode.message());
    EXPECT_EQ(std::string(inFile.what()), "t.json: " + path + ": " + inCode.message());
    // The engine, given the scene built in code: refused before anything is cut, the same way.
    scene::Engine engine(grid());
    const Error inEngine = errorOf([&] { engine.update(doc, anchorsOf(doc)); });
    EXPECT_EQ(inEngine.context().keyPath(), path) << inEngine.what();
    EXPECT_EQ(inEngine.message(), inCode.message());
    EXPECT_EQ(inEngine.code(), ErrorCode::InvalidArgument);
    EXPECT_EQ(engine.live().faceCount(), grid().faceCount());
    EXPECT_TRUE(engine.document().placements.empty());
    // keepGoing: not cut, and its status says why with the key.
    scene::EngineOptions kg;
    kg.keepGoing = true;
    scene::Engine lenient(grid(), kg);
    lenient.update(doc, anchorsOf(doc));
    ASSERT_EQ(lenient.status().size(), 1u);
    EXPECT_FALSE(lenient.status()[0].cut);
    EXPECT_EQ(lenient.status()[0].error(), std::string(c.key) + ": " + inCode.message());
    ASSERT_TRUE(lenient.status()[0].failure.has_value());
    EXPECT_EQ(lenient.status()[0].failure->context().keyPath(), path);
  }
  // The valid document passes all three.
  EXPECT_NO_THROW(scene::validate(validDoc()));
  EXPECT_NO_THROW((void)io::sceneFromJson(io::sceneToJson(validDoc()), "t.json"));
  scene::Engine engine(grid());
  engine.update(validDoc(), anchorsOf(validDoc()));
  EXPECT_TRUE(engine.status()[0].cut) << engine.status()[0].error();
}

TEST(Validate, TheMessagesSayWhatWasGiven) {
  scene::Scene doc = validDoc();
  doc.placements[0].scale = 0;
  EXPECT_EQ(std::string(errorOf([&] { scene::validate(doc); }).what()), "placements[0].scale: must be > 0, got 0");
  doc = validDoc();
  doc.placements[0].region.k = 0;
  EXPECT_EQ(std::string(errorOf([&] { scene::validate(doc); }).what()),
            "placements[0].region.k: must be in [1, 10], got 0");
  doc = validDoc();
  doc.placements[0].pattern = "circular";
  doc.placements[0].params["n"] = 7.5;
  EXPECT_EQ(std::string(errorOf([&] { scene::validate(doc); }).what()),
            "placements[0].params.n: must be a whole number (parameter 'n' is a count), got 7.5");
  // Non-finite values, which a file cannot spell, are refused for scenes built in code.
  doc = validDoc();
  doc.placements[0].rotationDeg = std::nan("");
  EXPECT_EQ(errorOf([&] { scene::validate(doc); }).context().keyPath(), "placements[0].rotation_deg");
  doc = validDoc();
  doc.placements[0].scale = INFINITY;
  EXPECT_EQ(errorOf([&] { scene::validate(doc); }).context().keyPath(), "placements[0].scale");
  doc = validDoc();
  doc.camera.up = doc.camera.target - doc.camera.eye;
  EXPECT_EQ(std::string(errorOf([&] { scene::validate(doc); }).what()),
            "camera.up: must not be parallel to the view direction");
  scene::Engine engine(grid());
  EXPECT_EQ(errorOf([&] { engine.update(doc, anchorsOf(doc)); }).context().key, "camera.up");
}

TEST(Validate, AValidPlacementCarriesItsResolvedForm) {
  scene::Placement p = validDoc().placements[0];
  p.pattern = "circular";
  p.params = {{"n", 7}};
  const scene::ValidPlacement v = scene::validate(p);
  EXPECT_EQ(v.params().pattern(), "circular");
  EXPECT_EQ(v.params()["n"], 7);
  EXPECT_TRUE(v.params().given("n"));
  EXPECT_FALSE(v.params().given("d_c"));
  EXPECT_EQ(v.params().values().size(), v.info().params.size()) << "every parameter, defaults filled in";
  EXPECT_EQ(v.distance(), surface::RegionDistance::Euclidean);
  EXPECT_FALSE(v.drawnOrGeodesic());
  p.region.distance = scene::RegionDistance::Geodesic;
  EXPECT_TRUE(scene::validate(p).drawnOrGeodesic());
  // A strip's default distance is geodesic.
  p.pattern = "free-line";
  p.params.clear();
  p.region.distance = scene::RegionDistance::ModeDefault;
  p.region.mode = scene::RegionMode::Strip;
  p.region.width = 0.1;
  p.region.curve = {surfacePoint(0.2, 0.2), surfacePoint(0.5, 0.3)};
  EXPECT_EQ(scene::validate(p).distance(), surface::RegionDistance::Geodesic);
  // The pattern's input is the resolved form, at the placement's tolerances in pattern units.
  const pattern::PatternInput in = scene::patternInputFor(scene::validate(p));
  EXPECT_EQ(in.params, scene::validate(p).params());
  EXPECT_EQ(in.tolerance, scene::kPatternTolerance);
  EXPECT_EQ(in.scale, p.scale);
}

// A mirror partner's drawn region is its reflected samples: its pixel points have no partner
// on screen and are dropped (scene/mirror.h). Such a region passes with its samples alone, and
// only with enough of them; a region with neither points nor samples is refused as before.
TEST(Validate, ADrawnRegionResolvedOnTheModelNeedsNoPoints) {
  scene::Placement p = validDoc().placements[0];
  p.pattern = "crescent-region";
  p.region.mode = scene::RegionMode::Boundary;
  p.region.samples = {Vec3(0.1, 0.1, 0), Vec3(0.6, 0.1, 0), Vec3(0.4, 0.5, 0)};
  EXPECT_NO_THROW((void)scene::validate(p));
  p.region.samples.pop_back();
  EXPECT_EQ(errorOf([&] { (void)scene::validate(p); }).context().key, "region.boundary");
  p.pattern = "free-line";
  p.region.mode = scene::RegionMode::Strip;
  p.region.width = 0.1;
  EXPECT_NO_THROW((void)scene::validate(p)) << "two samples make a strip's line";
  p.region.samples.clear();
  EXPECT_EQ(errorOf([&] { (void)scene::validate(p); }).context().key, "region.curve");
}

TEST(Validate, TheEnumsKeepTheFilesSpelling) {
  for (scene::RegionMode m : {scene::RegionMode::Circle, scene::RegionMode::Strip, scene::RegionMode::Boundary})
    EXPECT_EQ(scene::regionModeNamed(scene::toString(m)), m);
  for (scene::RegionDistance d : {scene::RegionDistance::Euclidean, scene::RegionDistance::Geodesic})
    EXPECT_EQ(scene::regionDistanceNamed(scene::toString(d)), d);
  for (scene::MirrorPlaneKind k :
       {scene::MirrorPlaneKind::Auto, scene::MirrorPlaneKind::Principal, scene::MirrorPlaneKind::Given})
    EXPECT_EQ(scene::mirrorPlaneNamed(scene::toString(k)), k);
  EXPECT_EQ(scene::toString(scene::RegionMode::Boundary), "boundary");
  EXPECT_EQ(scene::toString(scene::RegionDistance::Geodesic), "geodesic");
  EXPECT_EQ(scene::toString(scene::MirrorPlaneKind::Principal), "principal");
  EXPECT_FALSE(scene::regionModeNamed("spiral").has_value());
  EXPECT_FALSE(scene::regionDistanceNamed("").has_value()) << "the mode's default is not written";
}

TEST(ErrorContext, TheMessageIsComposedFromItsFields) {
  Error e(ErrorCode::InvalidArgument, "must be > 0, got 0");
  EXPECT_EQ(std::string(e.what()), "must be > 0, got 0");
  e.atKey("scale");
  EXPECT_EQ(std::string(e.what()), "scale: must be > 0, got 0");
  e.atPlacement({2, false, "eye1"});
  EXPECT_EQ(std::string(e.what()), "placements[2].scale: must be > 0, got 0");
  EXPECT_EQ(e.reason(), "scale: must be > 0, got 0");
  e.inFile("s.json");
  e.inFile("other.json");  // the first file named stays
  e.atFrame(3, 0.5);
  EXPECT_EQ(std::string(e.what()), "s.json: frame 3 (t = 0.5 s): placements[2].scale: must be > 0, got 0");
  EXPECT_EQ(e.message(), "must be > 0, got 0");
  // A placement without a key is named; the placements in its way follow the message.
  Error b(ErrorCode::PatternDoesNotFit, "its anchor lies in a hole cut by an earlier placement");
  b.atPlacement({1, true, "nose"});
  b.blockedBy("the hole of ", {{0, false, "eye1"}});
  EXPECT_EQ(std::string(b.what()),
            "placement 1 (mirror partner) (nose): its anchor lies in a hole cut by an earlier placement (the "
            "hole of placement 0 (eye1))");
  b.mapPlacements([](const PlacementRef& r) { return PlacementRef{r.index + 5, r.partner, r.pattern}; });
  EXPECT_EQ(b.context().placement->index, 6u);
  EXPECT_EQ(b.context().blockers.front().index, 5u);
  EXPECT_EQ(b.reason(), "its anchor lies in a hole cut by an earlier placement (the hole of placement 5 (eye1))");
  // A check that does not know where its value sits: its key joined below the caller's.
  Error u(ErrorCode::InvalidArgument, "must be a face index >= 0");
  u.atKey("face");
  u.under("region.curve[1]");
  EXPECT_EQ(u.context().key, "region.curve[1].face");
}

// Mirror expansion moves the engine's (expanded) numbering to the document's as fields: the
// entry after a mirrored one is placement 1, not expanded placement 2, and its key stays.
// A parse error's file, line and key are fields too: the scene reader counts the line, the
// text is composed from them.
TEST(ErrorContext, AParseErrorKeepsFileLineAndKey) {
  const Error e = errorOf([] { (void)io::parseScene("{\"mesh\": \"m.obj\",\n \"camera\": {\"eye\": [0, 0, 1e999]}}", "big.json"); });
  EXPECT_EQ(e.code(), ErrorCode::ParseError) << e.what();
  EXPECT_EQ(e.context().origin, "big.json");
  ASSERT_TRUE(e.context().line.has_value()) << e.what();
  EXPECT_EQ(*e.context().line, 2u);
  EXPECT_EQ(e.context().key, "camera.eye[2]");
  EXPECT_EQ(e.message(), "number '1e999' overflows a double");
  EXPECT_EQ(std::string(e.what()), "big.json:2: camera.eye[2]: number '1e999' overflows a double");
  const Error bad = errorOf([] { (void)io::parseScene("{\"mesh\": \"m.obj\",\n\n \"placements\": [}", "bad.json"); });
  EXPECT_EQ(bad.context().line, std::optional<std::size_t>(3)) << bad.what();
  EXPECT_EQ(std::string(bad.what()).rfind("bad.json:3: invalid JSON", 0), 0u) << bad.what();
}

TEST(ErrorContext, PlacementAndKeySurviveMirrorExpansion) {
  scene::Scene doc = validDoc();
  doc.placements[0].mirror = scene::MirrorSpec{scene::MirrorPlaneKind::Given, 0, Vec3(0), Vec3(1, 0, 0)};
  scene::Placement bad = validDoc().placements[0];
  bad.region.k = 0;
  bad.anchor.surface = at(-0.3, -0.5);
  doc.placements.push_back(bad);
  const std::vector<scene::SurfaceAnchor> anchors = anchorsOf(doc);
  scene::SceneCutter cutter(grid());
  const Error e = errorOf([&] { cutter.apply(doc, anchors); });
  ASSERT_TRUE(e.context().placement.has_value()) << e.what();
  EXPECT_EQ(e.context().placement->index, 1u) << e.what();
  EXPECT_FALSE(e.context().placement->partner);
  EXPECT_EQ(e.context().key, "region.k");
  EXPECT_EQ(std::string(e.what()), "placements[1].region.k: must be in [1, 10], got 0");
  // keepGoing: its status in the document says the same, without the name.
  scene::EngineOptions kg;
  kg.keepGoing = true;
  scene::SceneCutter lenient(grid(), kg);
  lenient.apply(doc, anchors);
  const auto st = lenient.documentStatus();
  ASSERT_EQ(st.size(), 2u);
  EXPECT_TRUE(st[0].cut) << st[0].error;
  EXPECT_FALSE(st[1].cut);
  EXPECT_EQ(st[1].error, "region.k: must be in [1, 10], got 0");
  // The engine's own status, moved to the document: the expanded index 2 is entry 1.
  const scene::ExpandedScene& x = lenient.expanded();
  ASSERT_EQ(x.scene.placements.size(), 3u);
  const Error inDoc = x.toDocument(*lenient.engine().status()[2].failure);
  EXPECT_EQ(inDoc.context().keyPath(), "placements[1].region.k");
  EXPECT_EQ(lenient.engine().status()[2].failure->context().keyPath(), "placements[2].region.k")
      << "the engine numbers the expanded placements";
}

// An animation frame's document has only the visible placements: its errors name the scene
// file's placement (animate::inAnimatedDocument) and the frame, as fields.
TEST(ErrorContext, PlacementAndKeySurviveAnimationFrames) {
  scene::Scene doc = validDoc();
  scene::Placement bad = doc.placements[0];
  bad.anchor.surface = at(-0.3, -0.5);
  bad.region.k = 0;
  doc.placements.push_back(bad);
  scene::Track hide;
  hide.kind = scene::TrackKind::Visible;
  hide.placement = 0;
  hide.interpolation = scene::Interpolation::Step;
  scene::TrackKey on, off;
  on.t = 0;
  on.value.x = 1;
  off.t = 1;
  off.value.x = 0;
  hide.keys = {on, off};
  doc.animation.tracks = {hide};
  const animate::Animator animator(doc, &grid());
  const animate::FrameState state = animator.at(1.0);
  ASSERT_EQ(state.doc.placements.size(), 1u) << "placement 0 is hidden at t = 1";
  std::vector<scene::SurfaceAnchor> anchors;
  for (const auto& p : state.doc.placements) anchors.push_back(*p.anchor.surface);
  scene::Engine engine(grid());
  const Error inFrame = errorOf([&] { engine.update(state.doc, anchors); });
  EXPECT_EQ(inFrame.context().keyPath(), "placements[0].region.k") << "the frame's own numbering";
  Error e = animate::inAnimatedDocument(inFrame, state.sourcePlacement);
  e.atFrame(2, 1.0);
  EXPECT_EQ(e.context().placement->index, 1u);
  EXPECT_EQ(e.context().key, "region.k");
  EXPECT_EQ(std::string(e.what()), "frame 2 (t = 1 s): placements[1].region.k: must be in [1, 10], got 0");
  EXPECT_EQ(e.message(), inFrame.message()) << "the message itself is not rewritten";
}
