// jianzhi animate SCENE -o DIR: the animated document (paper §6) evaluated at every frame time,
// brought to the engine (which re-cuts what changed), rendered and written as
// DIR/frame_00001.png ...; optionally an MP4 through ffmpeg and the cut mesh of every frame.
#include <csignal>
#include <cstdio>
#include <iostream>
#include <regex>
#include <sstream>

#include "anim/evaluate.h"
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

// The engine names placements by their index in the document it was given (the visible
// ones); the user knows them by their index in the scene file.
std::string renumber(const std::string& message, const std::vector<std::size_t>& source) {
  static const std::regex re(R"(^placement (\d+))");
  std::smatch m;
  if (!std::regex_search(message, m, re)) return message;
  const std::size_t i = std::stoul(m[1].str());
  if (i >= source.size()) return message;
  return "placement " + std::to_string(source[i]) + m.suffix().str();
}

struct Split {
  double cut = 0, render = 0, encode = 0, mesh = 0;
};

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void addAnimateCommand(CLI::App& app) {
  struct Opts {
    std::string scene, out, size, mp4, objDir, gltf;
    double fps = 24;
    std::optional<double> from, to;
    bool keepGoing = false;
    bool repair = false;
    bool showStrokes = false;
    LookOptions look;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("animate", "Render an animated scene to PNG frames (and an MP4)");
  cmd->add_option("scene", o->scene, "Scene file (.json) with an \"animation\" block")->required();
  cmd->add_option("-o,--out", o->out, "Folder for frame_00001.png ... (created if missing)")->required();
  cmd->add_option("--fps", o->fps, "Frames per second")->capture_default_str();
  cmd->add_option("--from", o->from, "First frame time, seconds (default 0)");
  cmd->add_option("--to", o->to, "Last frame time, seconds (default: the animation's end)");
  cmd->add_option("--size", o->size, "Frame size WIDTHxHEIGHT (default: the scene camera's)");
  cmd->add_option("--mp4", o->mp4, "Also encode the frames into this MP4 (needs ffmpeg)");
  cmd->add_option("--obj-dir", o->objDir, "Also write each frame's cut mesh as frame_00001.obj ... here");
  cmd->add_option("--gltf", o->gltf,
                  "Also write the cut meshes as one glTF (.gltf/.glb): a node per frame, shown in turn");
  cmd->add_flag("--repair", o->repair, "Repair the mesh first (duplicate and zero-area faces, non-manifold edges and vertices, orientation, open seams; docs/repair.md): cuts are then not refused for those defects");
  cmd->add_flag("--show-strokes", o->showStrokes,
                "Draw the strip curves and drawn boundaries (magenta) and anchors (cyan rings) over every frame");
  cmd->add_flag("--keep-going", o->keepGoing,
                "A placement that cannot be cut at some frame is reported and left uncut there");
  o->look.add(*cmd);
  cmd->callback([o] {
    bool interrupted = false;
    int written = 0;
    {
      const std::filesystem::path scenePath = o->scene;
      scene::Scene doc = io::readScene(scenePath);
      const std::filesystem::path meshPath = io::existingMeshPath(scenePath, doc);
      const std::filesystem::path outDir = o->out;
      if (!o->mp4.empty()) checkNotInput(o->mp4, {scenePath, meshPath});
      if (!o->gltf.empty()) {
        checkNotInput(o->gltf, {scenePath, meshPath});
        const auto ext = std::filesystem::path(o->gltf).extension();
        if (ext != ".gltf" && ext != ".glb")
          throw Error(ErrorCode::InvalidArgument, "--gltf: " + o->gltf + ": expected a .gltf or .glb file name");
      }
      int width = doc.camera.width, height = doc.camera.height;
      if (!o->size.empty()) {
        char x = 0;
        std::istringstream is(o->size);
        if (!(is >> width >> x >> height) || x != 'x' || !is.eof() || width < 16 || height < 16 ||
            width > 16384 || height > 16384)
          throw Error(ErrorCode::InvalidArgument, "--size: expected WIDTHxHEIGHT within 16..16384, got '" + o->size + "'");
      }
      const double from = o->from.value_or(0.0);
      const double to = o->to.value_or(std::max(from, doc.animation.endTime()));
      const std::vector<double> times = anim::frameTimes(from, to, o->fps);
      const std::filesystem::path ffmpeg = o->mp4.empty() ? std::filesystem::path() : findFfmpeg();
      const Look look = o->look.resolve(io::resolveLook(scenePath, doc));
      if (!look.background.empty() && !o->mp4.empty()) checkNotInput(o->mp4, {look.background});
      const auto background = loadBackground(look, o->look.backgroundOrigin());
      const surface::Mesh base = io::readSceneMesh(meshPath, doc, o->repair);

      Gpu gpu;
      // Pixel anchors are resolved once, at the document's own camera: a pattern stays on the
      // surface point it was placed on while the camera moves (and anchor tracks move surface
      // points). Strokes keep their pixels: prepareScene resolves them at the document's
      // camera each frame, as apply does.
      bool pixel = false;
      for (const auto& p : doc.placements) pixel |= p.anchor.pixel.has_value();
      if (pixel) {
        gpu.renderer().upload(base.toSoup());
        // --keep-going: a pixel off the model stays a pixel, and every frame leaves it out and
        // says why (as for a stroke that leaves the model).
        std::vector<std::string> unresolved;
        const auto anchors = render::resolveAnchors(gpu.renderer(), base, doc, o->keepGoing ? &unresolved : nullptr);
        for (std::size_t i = 0; i < doc.placements.size(); ++i) {
          if (i < unresolved.size() && !unresolved[i].empty()) continue;
          doc.placements[i].anchor.pixel.reset();
          doc.placements[i].anchor.surface = anchors[i];
        }
      }
      const anim::Animator animator(doc, &base);
      scene::EngineOptions eo;
      eo.keepGoing = o->keepGoing;
      scene::Engine engine(base, eo);

      std::filesystem::create_directories(outDir);
      if (!o->objDir.empty()) std::filesystem::create_directories(o->objDir);
      gInterrupted = 0;
      auto* previous = std::signal(SIGINT, onSigint);

      render::Frame frame;
      std::uint64_t uploaded = ~std::uint64_t(0);
      Split split;
      Progress progress(int(times.size()));
      std::size_t failedFrames = 0;
      std::unique_ptr<io::GltfSequenceWriter> gltf;
      if (!o->gltf.empty()) gltf = std::make_unique<io::GltfSequenceWriter>();
      bool cleanPrevious = false;
      std::size_t clippedFrames = 0;
      std::string firstClipped;
      scene::Scene previousDoc;
      try {
        for (std::size_t k = 0; k < times.size(); ++k) {
          if (gInterrupted) break;
          const double t = times[k];
          const std::string when = "frame " + std::to_string(k + 1) + " (t = " + seconds(t) + " s)";
          auto t0 = std::chrono::steady_clock::now();
          const anim::FrameState state = animator.at(t);
          std::vector<std::size_t> source = state.sourcePlacement;
          // The still document at t goes the way apply takes (cli/pipeline.h): strokes
          // resolved, mirrored placements expanded; then the engine re-cuts what changed.
          auto named = [&](const std::string& msg) { return when + ": " + renumber(msg, source); };
          scene::ExpandedScene x;
          std::vector<std::string> skipped;  // placements left out of this frame (--keep-going)
          try {
            x = prepareScene(gpu, base, state.doc);
          } catch (const Error& e) {
            if (!o->keepGoing) throw Error(e.code(), named(e.what()));
            // Prepare the placements one by one and leave out those that cannot be.
            scene::Scene kept = state.doc;
            kept.placements.clear();
            std::vector<std::size_t> keptSource;
            for (std::size_t i = 0; i < state.doc.placements.size(); ++i) {
              scene::Scene one = state.doc;
              one.placements = {state.doc.placements[i]};
              try {
                (void)prepareScene(gpu, base, one);
                kept.placements.push_back(state.doc.placements[i]);
                keptSource.push_back(source[i]);
              } catch (const Error& e1) {
                skipped.push_back("placement " + std::to_string(source[i]) + " (" + state.doc.placements[i].pattern +
                                  ") not cut: " + renumber(e1.what(), {source[i]}));
              }
            }
            x = prepareScene(gpu, base, kept);
            source = keptSource;  // the names below go through source
          }
          // Preparing a scene with pixel strokes drew the base mesh.
          if (usesPixels(state.doc)) uploaded = ~std::uint64_t(0);
          std::vector<std::string> names;  // per expanded placement, as the scene file numbers it
          for (std::size_t i = 0; i < x.scene.placements.size(); ++i)
            names.push_back(renumber(x.name(i), source) + " (" + x.scene.placements[i].pattern + ")");
          bool fellBack = false;
          // The engine keeps the cut between calls; a frame that cuts what the last one cut
          // (camera-only motion, held keys) costs nothing whatever engine is behind it.
          const bool unchanged = k > 0 && cleanPrevious && skipped.empty() && anim::sameCut(x.scene, previousDoc);
          try {
            if (!unchanged) engine.update(x.scene, x.anchors);
          } catch (const Error& e) {
            if (!o->keepGoing) throw Error(e.code(), named(x.rename(e).what()));
            // An engine that throws despite keepGoing: cut the placements that can be cut, one
            // prefix at a time, and leave the others out of this frame.
            scene::Scene partial = x.scene;
            partial.placements.clear();
            std::vector<scene::SurfaceAnchor> kept;
            std::vector<std::string> keptNames;
            for (std::size_t i = 0; i < x.scene.placements.size(); ++i) {
              partial.placements.push_back(x.scene.placements[i]);
              kept.push_back(x.anchors[i]);
              try {
                engine.update(partial, kept);
                keptNames.push_back(names[i]);
              } catch (const Error& e2) {
                skipped.push_back(names[i] + " not cut: " + e2.what());
                partial.placements.pop_back();
                kept.pop_back();
              }
            }
            engine.update(partial, kept);
            names = keptNames;
            fellBack = true;
          }
          for (const auto& msg : skipped) {
            progress.finish();
            std::cerr << when << ": " << msg << "\n";
          }
          const auto& status = engine.status();
          bool failed = fellBack || !skipped.empty();
          for (std::size_t i = 0; i < status.size() && i < names.size(); ++i)
            if (!status[i].cut) {
              failed = true;
              progress.finish();
              std::cerr << when << ": " << names[i] << " not cut: " << status[i].error << "\n";
            }
          failedFrames += failed;
          cleanPrevious = !failed;
          previousDoc = x.scene;
          split.cut += msSince(t0);

          t0 = std::chrono::steady_clock::now();
          if (engine.revision() != uploaded) {
            uploadLook(gpu, engine.live(), look);
            uploaded = engine.revision();
          }
          Camera cam = state.view;
          cam.width = width;
          cam.height = height;
          cam = drawingCamera(cam, engine.live());
          // A camera track that moves the eye into the model (or given planes too tight):
          // said for the first frame it happens, and how many frames did.
          if (const std::string why = clipProblem(cam, engine.live()); !why.empty() && clippedFrames++ == 0) {
            progress.finish();
            std::cerr << "jianzhi: warning: " << when << ": " << why << "\n";
            firstClipped = when;
          }
          renderUploadedLook(gpu, cam, look, background, frame);
          if (o->showStrokes) drawStrokeMarks(frame, cam, strokeMarks(x, base));
          split.render += msSince(t0);

          t0 = std::chrono::steady_clock::now();
          io::writePng(outDir / frameName(k, "png"), frame.width, frame.height, frame.rgba, kFramePngLevel);
          split.encode += msSince(t0);
          if (!o->objDir.empty()) {
            t0 = std::chrono::steady_clock::now();
            io::writeMesh(std::filesystem::path(o->objDir) / frameName(k, "obj"), engine.exportMesh());
            split.mesh += msSince(t0);
          }
          if (gltf) {
            t0 = std::chrono::steady_clock::now();
            gltf->addFrame(engine.exportMesh(), t - from);  // the glTF animation starts at 0
            split.mesh += msSince(t0);
          }
          ++written;
          progress.step(int(k + 1), "t = " + seconds(t) + " s");
        }
      } catch (...) {
        progress.finish();
        std::signal(SIGINT, previous);
        if (written > 0) std::cerr << "jianzhi: " << written << " frames written to " << outDir.string() << "\n";
        throw;
      }
      progress.finish();
      if (clippedFrames > 1)
        std::cerr << "jianzhi: warning: the model is clipped by the camera's planes in " << clippedFrames
                  << " frames (the first: " << firstClipped << ")\n";
      interrupted = gInterrupted != 0;
      const double total = progress.elapsedSeconds();
      std::printf("wrote %d frames to %s (%.1f s, %.0f ms/frame: cut %.1f, render %.1f, png %.1f",
                  written, outDir.string().c_str(), total, written ? 1000 * total / written : 0.0,
                  written ? split.cut / written : 0.0, written ? split.render / written : 0.0,
                  written ? split.encode / written : 0.0);
      if (!o->objDir.empty() || gltf) std::printf(", meshes %.1f", written ? split.mesh / written : 0.0);
      std::printf(")\n");
      if (failedFrames > 0) std::printf("%zu frames with placements left uncut (--keep-going)\n", failedFrames);
      std::fflush(stdout);
      if (gltf && !interrupted && written > 0) {
        gltf->write(o->gltf);  // atomic, like every output
        std::cout << "wrote " << o->gltf << " (" << gltf->frameCount() << " frames)\n";
      }
      // Ctrl+C during encoding stops ffmpeg too (same process group); the handler stays
      // installed until then so that the temporary MP4 is removed, never left half written.
      if (!interrupted && !o->mp4.empty()) {
        try {
          encodeMp4(ffmpeg, (outDir / "frame_%05d.png").string(), written, o->fps, o->mp4);
        } catch (const Error&) {
          if (!gInterrupted) {
            std::signal(SIGINT, previous);
            throw;
          }
        }
        if (gInterrupted) interrupted = true;
        else std::cout << "wrote " << o->mp4 << "\n";
      }
      std::signal(SIGINT, previous);
    }
    if (interrupted) {
      std::cerr << "jianzhi: interrupted: " << written << " frames written"
                << (o->mp4.empty() ? "" : ", no MP4") << "\n";
      std::exit(130);
    }
  });
}

}  // namespace jz::cli
