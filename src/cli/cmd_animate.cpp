// jianzhi animate SCENE -o DIR: the animated document (paper §6) evaluated at every frame time,
// brought to the engine (which re-cuts what changed), rendered and written as
// DIR/frame_00001.png ...; optionally an MP4 through ffmpeg and the cut mesh of every frame.
// Three parts: the options, the inputs they name (loaded and checked before any frame), and
// the frame loop.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "animate/evaluate.h"
#include "cli/clip_check.h"
#include "cli/commands.h"
#include "cli/ffmpeg.h"
#include "cli/look_options.h"
#include "cli/stroke_overlay.h"
#include "cli/pipeline.h"
#include "cli/progress.h"
#include "core/error.h"
#include "io/gltf_writer.h"
#include "io/mesh_io.h"
#include "io/png.h"
#include "io/repaired_anchors.h"
#include "io/scene_json.h"
#include "render/anchor_resolver.h"
#include "scene/engine.h"

namespace jz::cli {
namespace {

// zlib level of the frames (io/png.h): stb's encoder cost more than cutting and rendering a
// frame together; zlib at level 1 is several times faster and no larger.
constexpr int kFramePngLevel = 1;

volatile std::sig_atomic_t gInterrupted = 0;
extern "C" void onSigint(int) { gInterrupted = 1; }

std::string frameName(std::size_t k, const char* ext) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%05zu.%s", k + 1, ext);
  return buf;
}

std::string seconds(double t) {
  std::ostringstream o;
  o << t;
  return o.str();
}

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

struct AnimateOptions {
  std::string scene, out, size, mp4, objDir, gltf;
  double fps = 24;
  std::optional<double> from, to;
  bool keepGoing = false;
  bool repair = false;
  bool showStrokes = false;
  LookOptions look;
};

void addOptions(CLI::App& cmd, AnimateOptions& o) {
  cmd.add_option("scene", o.scene, "Scene file (.json) with an \"animation\" block")->required();
  cmd.add_option("-o,--out", o.out, "Folder for frame_00001.png ... (created if missing)")->required();
  cmd.add_option("--fps", o.fps, "Frames per second")->capture_default_str();
  cmd.add_option("--from", o.from, "First frame time, seconds (default 0)");
  cmd.add_option("--to", o.to, "Last frame time, seconds (default: the animation's end)");
  cmd.add_option("--size", o.size, "Frame size WIDTHxHEIGHT (default: the scene camera's)");
  cmd.add_option("--mp4", o.mp4, "Also encode the frames into this MP4 (needs ffmpeg)");
  cmd.add_option("--obj-dir", o.objDir, "Also write each frame's cut mesh as frame_00001.obj ... here");
  cmd.add_option("--gltf", o.gltf,
                 "Also write the cut meshes as one glTF (.gltf/.glb): a node per frame, shown in turn");
  cmd.add_flag("--repair", o.repair, "Repair the mesh first (duplicate and zero-area faces, non-manifold edges and vertices, orientation, open seams; docs/repair.md): cuts are then not refused for those defects");
  cmd.add_flag("--show-strokes", o.showStrokes,
               "Draw the strip curves and drawn boundaries (magenta) and anchors (cyan rings) over every frame");
  cmd.add_flag("--keep-going", o.keepGoing,
               "A placement that cannot be cut at some frame is reported and left uncut there");
  o.look.add(cmd);
}

// What the frames are made from, read and checked before the first frame.
struct AnimateInputs {
  std::filesystem::path scenePath, meshPath, outDir, ffmpeg;
  scene::Scene doc;  // its pixel anchors resolved on base (but those --keep-going leaves out)
  surface::Mesh base;
  Look look;
  std::shared_ptr<const render::BackgroundImage> background;
  std::vector<double> times;
  double from = 0;
  int width = 0, height = 0;  // of every frame
};

// Pixel anchors are resolved once, at the document's own camera: a pattern stays on the
// surface point it was placed on while the camera moves (and anchor tracks move surface
// points). Strokes keep their pixels: prepareScene resolves them at the document's camera
// each frame, as apply does.
void resolvePixelAnchors(render::LazyGpu& gpu, AnimateInputs& in, bool keepGoing) {
  bool pixel = false;
  for (const auto& p : in.doc.placements) pixel |= p.anchor.pixel.has_value();
  if (!pixel) return;
  gpu.renderer().upload(in.base.toSoup());
  // --keep-going: a pixel off the model stays a pixel, and every frame leaves it out and says
  // why (as for a stroke that leaves the model).
  std::vector<std::string> unresolved;
  const auto anchors = render::resolveAnchors(gpu.renderer(), in.base, in.doc, keepGoing ? &unresolved : nullptr);
  for (std::size_t i = 0; i < in.doc.placements.size(); ++i) {
    if (i < unresolved.size() && !unresolved[i].empty()) continue;
    in.doc.placements[i].anchor.pixel.reset();
    in.doc.placements[i].anchor.surface = anchors[i];
  }
}

AnimateInputs loadInputs(const AnimateOptions& o, render::LazyGpu& gpu) {
  AnimateInputs in;
  in.scenePath = o.scene;
  in.doc = io::readScene(in.scenePath);
  in.meshPath = io::existingMeshPath(in.scenePath, in.doc);
  in.outDir = o.out;
  if (!o.mp4.empty()) checkNotInput(o.mp4, {in.scenePath, in.meshPath});
  if (!o.gltf.empty()) {
    checkNotInput(o.gltf, {in.scenePath, in.meshPath});
    const auto ext = std::filesystem::path(o.gltf).extension();
    if (ext != ".gltf" && ext != ".glb")
      throw Error(ErrorCode::InvalidArgument, "--gltf: " + o.gltf + ": expected a .gltf or .glb file name");
  }
  in.width = in.doc.camera.width;
  in.height = in.doc.camera.height;
  if (!o.size.empty()) {
    char x = 0;
    std::istringstream is(o.size);
    if (!(is >> in.width >> x >> in.height) || x != 'x' || !is.eof() || in.width < 16 || in.height < 16 ||
        in.width > 16384 || in.height > 16384)
      throw Error(ErrorCode::InvalidArgument, "--size: expected WIDTHxHEIGHT within 16..16384, got '" + o.size + "'");
  }
  in.from = o.from.value_or(0.0);
  const double to = o.to.value_or(std::max(in.from, in.doc.animation.endTime()));
  in.times = animate::frameTimes(in.from, to, o.fps);
  if (!o.mp4.empty()) in.ffmpeg = findFfmpeg();
  in.look = o.look.resolve(io::resolveLook(in.scenePath, in.doc));
  if (!in.look.background.empty() && !o.mp4.empty()) checkNotInput(o.mp4, {in.look.background});
  in.background = loadBackground(in.look, o.look.backgroundOrigin());
  in.base = io::readSceneMesh(in.meshPath, in.doc, o.repair);
  resolvePixelAnchors(gpu, in, o.keepGoing);
  return in;
}

struct Split {
  double cut = 0, render = 0, encode = 0, mesh = 0;
};

// The frames: each frame's still document (animate/evaluate.h) prepared as apply prepares one
// (strokes resolved, mirrors expanded), brought to the engine, rendered and written. Errors
// name placements as the scene file numbers them: the engine's (expanded, visible) numbering
// is mapped back through the error's fields (ExpandedScene::toDocument, then the frame's
// visible placements), and the frame is added as a field too.
class FrameLoop {
 public:
  FrameLoop(const AnimateOptions& o, const AnimateInputs& in, render::LazyGpu& gpu)
      : o_(o), in_(in), gpu_(gpu), animator_(in.doc, &in_.base), engine_(in.base, engineOptions(o)),
        progress_(int(in.times.size())) {
    if (!o.gltf.empty()) gltf_ = std::make_unique<io::GltfSequenceWriter>();
  }

  // Every frame, until Ctrl+C. On an error, says how many frames were written and rethrows.
  void run() {
    try {
      for (std::size_t k = 0; k < in_.times.size() && !gInterrupted; ++k) makeFrame(k);
    } catch (...) {
      progress_.finish();
      if (written_ > 0) std::cerr << "jianzhi: " << written_ << " frames written to " << in_.outDir.string() << "\n";
      throw;
    }
    progress_.finish();
    if (clippedFrames_ > 1)
      std::cerr << "jianzhi: warning: the model is clipped by the camera's planes in " << clippedFrames_
                << " frames (the first: " << firstClipped_ << ")\n";
  }

  [[nodiscard]] int written() const { return written_; }
  [[nodiscard]] const Split& split() const { return split_; }
  [[nodiscard]] std::size_t failedFrames() const { return failedFrames_; }
  [[nodiscard]] io::GltfSequenceWriter* gltf() const { return gltf_.get(); }
  [[nodiscard]] double elapsedSeconds() const { return progress_.elapsedSeconds(); }

 private:
  static scene::EngineOptions engineOptions(const AnimateOptions& o) {
    scene::EngineOptions eo;
    eo.keepGoing = o.keepGoing;
    return eo;
  }

  // One frame's document, ready for the engine.
  struct Prepared {
    scene::ExpandedScene x;
    std::vector<std::size_t> source;  // per placement of x's document, its index in the scene file
    std::vector<std::string> skipped;  // placements left out (--keep-going), "placement i (p) not cut: why"
  };

  // "placement i (mirror partner) (p) not cut: why", naming what the error names (as the
  // scene file numbers it), or fallback.
  static std::string notCut(const Error& e, PlacementRef fallback, const std::vector<std::size_t>& source) {
    const Error inFile = animate::inAnimatedDocument(e, source);
    PlacementRef who = inFile.context().placement ? *inFile.context().placement : fallback;
    if (who.pattern.empty()) who.pattern = fallback.pattern;
    return who.name() + " not cut: " + e.reason();
  }
  // e as the scene file numbers its placements, at frame k.
  Error named(const Error& e, std::size_t k, const std::vector<std::size_t>& source) const {
    Error out = animate::inAnimatedDocument(e, source);
    out.atFrame(k + 1, in_.times[k]);
    return out;
  }

  Prepared prepare(const animate::FrameState& state, std::size_t k) {
    Prepared out;
    out.source = state.sourcePlacement;
    try {
      out.x = apply::prepareScene(gpu_, in_.base, state.doc);
    } catch (const Error& e) {
      if (!o_.keepGoing) throw named(e, k, out.source);
      // Prepare the placements one by one and leave out those that cannot be.
      scene::Scene kept = state.doc;
      kept.placements.clear();
      std::vector<std::size_t> keptSource;
      for (std::size_t i = 0; i < state.doc.placements.size(); ++i) {
        scene::Scene one = state.doc;
        one.placements = {state.doc.placements[i]};
        try {
          (void)apply::prepareScene(gpu_, in_.base, one);
          kept.placements.push_back(state.doc.placements[i]);
          keptSource.push_back(out.source[i]);
        } catch (const Error& e1) {
          out.skipped.push_back(notCut(e1, {out.source[i], false, state.doc.placements[i].pattern}, {out.source[i]}));
        }
      }
      out.x = apply::prepareScene(gpu_, in_.base, kept);
      out.source = keptSource;
    }
    // Preparing a scene with pixel strokes drew the base mesh.
    if (apply::usesPixels(state.doc)) uploaded_ = ~std::uint64_t(0);
    return out;
  }

  // Expanded placement i of f as the scene file numbers it, with its pattern.
  static PlacementRef fileRef(const Prepared& f, std::size_t i) {
    const PlacementRef r = f.x.documentRef(i, f.x.scene.placements[i].pattern);
    return {r.index < f.source.size() ? f.source[r.index] : r.index, r.partner, r.pattern};
  }

  // The engine brought to frame k's document. False when a placement was left uncut.
  bool cut(Prepared& f, std::size_t k) {
    const scene::ExpandedScene& x = f.x;
    // The engine keeps the cut between calls; a frame that cuts what the last one cut
    // (camera-only motion, held keys) costs nothing whatever engine is behind it.
    const bool unchanged = k > 0 && cleanPrevious_ && f.skipped.empty() && animate::sameCut(x.scene, previousDoc_);
    bool fellBack = false;
    std::vector<std::size_t> cutOnes(x.scene.placements.size());  // expanded index of each engine placement
    for (std::size_t i = 0; i < cutOnes.size(); ++i) cutOnes[i] = i;
    try {
      if (!unchanged) engine_.update(x.scene, x.anchors);
    } catch (const Error& e) {
      if (!o_.keepGoing) throw named(x.toDocument(e), k, f.source);
      cutOnes = cutPrefixes(f);
      fellBack = true;
    }
    const auto& status = engine_.status();
    bool failed = fellBack || !f.skipped.empty();
    for (std::size_t i = 0; i < status.size() && i < cutOnes.size(); ++i)
      if (!status[i].cut) {
        failed = true;
        const PlacementRef who = fileRef(f, cutOnes[i]);
        f.skipped.push_back(who.name() + " not cut: " +
                            animate::inAnimatedDocument(x.toDocument(*status[i].failure), f.source).reason());
      }
    previousDoc_ = x.scene;
    return !failed;
  }

  // An engine that throws despite keepGoing: cut the placements that can be cut, one prefix at
  // a time, and leave the others out of this frame. Returns the expanded index of each
  // placement the engine was given.
  std::vector<std::size_t> cutPrefixes(Prepared& f) {
    const scene::ExpandedScene& x = f.x;
    scene::Scene partial = x.scene;
    partial.placements.clear();
    std::vector<scene::SurfaceAnchor> kept;
    std::vector<std::size_t> keptIndex;
    for (std::size_t i = 0; i < x.scene.placements.size(); ++i) {
      partial.placements.push_back(x.scene.placements[i]);
      kept.push_back(x.anchors[i]);
      try {
        engine_.update(partial, kept);
        keptIndex.push_back(i);
      } catch (const Error& e2) {
        f.skipped.push_back(fileRef(f, i).name() + " not cut: " + e2.reason());
        partial.placements.pop_back();
        kept.pop_back();
      }
    }
    engine_.update(partial, kept);
    return keptIndex;
  }

  void makeFrame(std::size_t k) {
    const double t = in_.times[k];
    const std::string when = "frame " + std::to_string(k + 1) + " (t = " + seconds(t) + " s)";
    auto t0 = std::chrono::steady_clock::now();
    const animate::FrameState state = animator_.at(t);
    Prepared f = prepare(state, k);
    const bool clean = cut(f, k);
    for (const auto& msg : f.skipped) {
      progress_.finish();
      std::cerr << when << ": " << msg << "\n";
    }
    failedFrames_ += !clean;
    cleanPrevious_ = clean;
    split_.cut += msSince(t0);
    renderAndWrite(state.view, k, when, f.x);
    ++written_;
    progress_.step(int(k + 1), "t = " + seconds(t) + " s");
  }

  void renderAndWrite(Camera cam, std::size_t k, const std::string& when, const scene::ExpandedScene& x) {
    auto t0 = std::chrono::steady_clock::now();
    if (engine_.revision() != uploaded_) {
      uploadLook(gpu_, engine_.live(), in_.look);
      uploaded_ = engine_.revision();
    }
    cam.width = in_.width;
    cam.height = in_.height;
    cam = drawingCamera(cam, engine_.live());
    // A camera track that moves the eye into the model (or given planes too tight): said for
    // the first frame it happens, and how many frames did.
    if (const std::string why = clipProblem(cam, engine_.live()); !why.empty() && clippedFrames_++ == 0) {
      progress_.finish();
      std::cerr << "jianzhi: warning: " << when << ": " << why << "\n";
      firstClipped_ = when;
    }
    renderUploadedLook(gpu_, cam, in_.look, in_.background, frame_);
    if (o_.showStrokes) drawStrokeMarks(frame_, cam, strokeMarks(x, in_.base));
    split_.render += msSince(t0);

    t0 = std::chrono::steady_clock::now();
    io::writePng(in_.outDir / frameName(k, "png"), frame_.width, frame_.height, frame_.rgba, kFramePngLevel);
    split_.encode += msSince(t0);
    if (!o_.objDir.empty()) {
      t0 = std::chrono::steady_clock::now();
      io::writeMesh(std::filesystem::path(o_.objDir) / frameName(k, "obj"), engine_.exportMesh());
      split_.mesh += msSince(t0);
    }
    if (gltf_) {
      t0 = std::chrono::steady_clock::now();
      gltf_->addFrame(engine_.exportMesh(), in_.times[k] - in_.from);  // the glTF animation starts at 0
      split_.mesh += msSince(t0);
    }
  }

  const AnimateOptions& o_;
  const AnimateInputs& in_;
  render::LazyGpu& gpu_;
  const animate::Animator animator_;
  scene::Engine engine_;
  render::Frame frame_;
  std::uint64_t uploaded_ = ~std::uint64_t(0);
  Split split_;
  Progress progress_;
  std::size_t failedFrames_ = 0;
  std::size_t clippedFrames_ = 0;
  std::string firstClipped_;  // the first clipped frame's name
  std::unique_ptr<io::GltfSequenceWriter> gltf_;
  bool cleanPrevious_ = false;
  scene::Scene previousDoc_;
  int written_ = 0;
};

// The summary line, the glTF and the MP4 after the frames. Returns whether Ctrl+C stopped the
// command (during the frames or the encoding).
bool finish(const AnimateOptions& o, const AnimateInputs& in, const FrameLoop& loop) {
  bool interrupted = gInterrupted != 0;
  const int written = loop.written();
  const Split& split = loop.split();
  const double total = loop.elapsedSeconds();
  std::printf("wrote %d frames to %s (%.1f s, %.0f ms/frame: cut %.1f, render %.1f, png %.1f", written,
              in.outDir.string().c_str(), total, written ? 1000 * total / written : 0.0,
              written ? split.cut / written : 0.0, written ? split.render / written : 0.0,
              written ? split.encode / written : 0.0);
  if (!o.objDir.empty() || loop.gltf()) std::printf(", meshes %.1f", written ? split.mesh / written : 0.0);
  std::printf(")\n");
  if (loop.failedFrames() > 0) std::printf("%zu frames with placements left uncut (--keep-going)\n", loop.failedFrames());
  std::fflush(stdout);
  if (loop.gltf() && !interrupted && written > 0) {
    loop.gltf()->write(o.gltf);  // atomic, like every output
    std::cout << "wrote " << o.gltf << " (" << loop.gltf()->frameCount() << " frames)\n";
  }
  // Ctrl+C during encoding stops ffmpeg too (same process group); the handler stays
  // installed until then so that the temporary MP4 is removed, never left half written.
  if (!interrupted && !o.mp4.empty()) {
    try {
      encodeMp4(in.ffmpeg, (in.outDir / "frame_%05d.png").string(), written, o.fps, o.mp4);
    } catch (const Error&) {
      if (!gInterrupted) throw;
    }
    if (gInterrupted) interrupted = true;
    else std::cout << "wrote " << o.mp4 << "\n";
  }
  return interrupted;
}

// Restores the previous Ctrl+C handler however the command ends.
struct SigintHandler {
  SigintHandler() : previous(std::signal(SIGINT, onSigint)) { gInterrupted = 0; }
  ~SigintHandler() { std::signal(SIGINT, previous); }
  void (*previous)(int);
};

}  // namespace

void addAnimateCommand(CLI::App& app) {
  auto o = std::make_shared<AnimateOptions>();
  CLI::App* cmd = app.add_subcommand("animate", "Render an animated scene to PNG frames (and an MP4)");
  addOptions(*cmd, *o);
  cmd->callback([o] {
    bool interrupted = false;
    int written = 0;
    {
      render::LazyGpu gpu;
      const AnimateInputs in = loadInputs(*o, gpu);
      FrameLoop loop(*o, in, gpu);
      std::filesystem::create_directories(in.outDir);
      if (!o->objDir.empty()) std::filesystem::create_directories(o->objDir);
      const SigintHandler sigint;
      loop.run();
      written = loop.written();
      interrupted = finish(*o, in, loop);
    }
    if (interrupted) {
      std::cerr << "jianzhi: interrupted: " << written << " frames written" << (o->mp4.empty() ? "" : ", no MP4")
                << "\n";
      std::exit(130);
    }
  });
}

}  // namespace jz::cli
