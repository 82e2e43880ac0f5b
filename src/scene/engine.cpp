#include "scene/engine.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <map>
#include <set>
#include <unordered_map>

#include "core/timing.h"
#include "scene/mirror_layout.h"
#include "scene/scale_search.h"
#include "scene/validate.h"
#include "surface/mesh_editor.h"
#include "surface/region.h"
#include "surface/triangle_geometry.h"
#include "trim/cut_pattern.h"

namespace jz::scene {
namespace {

using surface::FaceId;
using surface::kInvalid;
using surface::VertexId;
using Tri = std::array<VertexId, 3>;
bool overlaps(const Box3& a, const Box3& b) {
  return !(a.hi.x < b.lo.x || b.hi.x < a.lo.x || a.hi.y < b.lo.y || b.hi.y < a.lo.y ||
           a.hi.z < b.lo.z || b.hi.z < a.lo.z);
}

// What one cut changed, as vertex triples: vertices are never deleted from the live mesh, so
// a triple names a face for good, whatever id an undo gave it back (MeshEditor::findFace).
struct CutData {
  struct Face {
    Tri v;
    int owner = -1;             // uid of the placement that made it, -1 = base mesh
    FaceId source = kInvalid;   // its base face
  };
  std::vector<Face> removed;    // faces the cut deleted
  std::vector<Face> added;      // faces the cut made (owner = the placement)
  std::vector<int> dependsOn;   // uids of the placements whose faces it read
  Box3 visitedBox;              // of every face it read
  Box3 touchedBox;              // of the faces it removed
  /// A placement with a mirror partner: its laid-out pattern on the surface, which the
  /// partner cuts reflected (scene/mirror_layout.h).
  std::shared_ptr<const SurfaceLayout> layout;
};

struct Record {
  int uid = -1;
  Placement placement;
  // scene::validate's verdict on placement, once (a record's placement never changes).
  std::optional<ValidPlacement> valid;
  std::optional<Error> invalid;
  SurfaceAnchor anchor;  // on the base mesh
  Vec3 up{0, 1, 0};
  bool applied = false;
  std::uint64_t seq = 0;  // when it was applied: undo goes in reverse
  CutData cut;
  PlacementStatus status;
  // keepGoing: a failure that depends only on the surface its attempt read is not tried
  // again while no cut of a placement before it changes a face in failedBox
  // (Impl::failureStillHolds): it would read the same faces and fail the same way.
  bool failureKeepable = false;
  std::uint64_t failedAt = 0;  // the live mesh's revision when it failed or was last checked
  Box3 failedBox;              // of every face its attempt read
};

}  // namespace

struct Engine::Impl {
  surface::Mesh base;
  surface::Mesh live;
  EngineOptions options;
  double diagonal = 0;
  double baseArea = 0;  // of every base face: regions' share of the model
  std::size_t baseVertices = 0;
  std::vector<char> baseVertexUnused;  // vertices no base face uses: kept on export
  // Per live face id (ids are never reused).
  std::vector<int> owner;
  std::vector<FaceId> source;
  // Base face -> its live pieces, for base faces that are no longer live themselves.
  std::unordered_map<FaceId, std::vector<FaceId>> descendants;
  std::map<int, std::unique_ptr<Record>> records;  // by uid
  std::vector<int> order;                           // uids in document order
  Scene doc;
  std::vector<PlacementStatus> status;
  std::uint64_t revision = 0;
  // Face ids added or deleted, one per revision step: changeLog[k] took the live mesh from
  // revision logBase + k to logBase + k + 1 (what a viewer needs to patch its GPU copy).
  std::vector<FaceId> changeLog;
  std::uint64_t logBase = 0;
  // Every cut, undo and redo of the update under way: whose, and the box of the faces it
  // removed or gave back (what a kept failure is checked against).
  struct EditEvent {
    std::uint64_t from;  // revision before it
    int uid;
    Box3 box;
  };
  std::vector<EditEvent> edits;
  int nextUid = 0;
  std::uint64_t nextSeq = 1;
  PatternCache patterns;

  // --- the live mesh ------------------------------------------------------------------

  FaceId add(const CutData::Face& face) {
    surface::MeshEditor ed(live);
    const FaceId f = ed.addFace(face.v[0], face.v[1], face.v[2]);
    if (f == kInvalid)
      throw Error(ErrorCode::Internal, "engine: a face could not be added back (non-manifold)");
    if (owner.size() <= std::size_t(f)) owner.resize(std::size_t(f) + 1, -1), source.resize(std::size_t(f) + 1, kInvalid);
    owner[std::size_t(f)] = face.owner;
    source[std::size_t(f)] = face.source;
    if (f != face.source) descendants[face.source].push_back(f);
    logChange(f);
    return f;
  }

  void remove(FaceId f) {
    surface::MeshEditor(live).deleteFace(f);
    const FaceId s = source[std::size_t(f)];
    if (f != s) {
      auto& d = descendants[s];
      d.erase(std::find(d.begin(), d.end(), f));
      if (d.empty()) descendants.erase(s);
    }
    logChange(f);
  }

  void logChange(FaceId f) {
    // Bounded: a reader that falls further behind than this redoes everything.
    if (changeLog.size() >= std::max<std::size_t>(std::size_t(1) << 20, 4 * live.faceCount())) {
      changeLog.clear();
      logBase = revision;
    }
    changeLog.push_back(f);
    ++revision;
  }

  FaceId find(const Tri& v) const {
    const FaceId f = surface::MeshEditor(const_cast<surface::Mesh&>(live)).findFace(v[0], v[1], v[2]);
    JZ_ASSERT(f != kInvalid, "engine: a recorded face is not in the live mesh");
    return f;
  }

  CutData::Face faceData(FaceId f) const {
    return {live.faceVertices(f), owner[std::size_t(f)], source[std::size_t(f)]};
  }

  void noteEdit(int uid, const Box3& box) { edits.push_back({revision, uid, box}); }

  // Whether r's last failure still holds: every cut, undo or redo of this update since it
  // failed (or since the last update, which checked the ones before) that changed faces in
  // the box it read belongs to a placement after it, in the new document or, for one that
  // went, in the old one. Those are not there in a from-scratch run when r is tried (tryCut
  // undoes any whose faces r reads), so r would read the same faces and fail the same way.
  // Costs this update's edits, never the mesh.
  bool failureStillHolds(const Record& r, const std::map<int, std::size_t>& newIndex,
                         const std::map<int, std::size_t>& oldIndex) const {
    if (!r.failureKeepable) return false;
    const std::size_t mine = newIndex.at(r.uid);
    const auto oldMine = oldIndex.find(r.uid);
    for (const EditEvent& e : edits) {
      if (e.from < r.failedAt || !overlaps(e.box, r.failedBox)) continue;
      if (const auto it = newIndex.find(e.uid); it != newIndex.end()) {
        if (it->second < mine) return false;
      } else if (const auto old = oldIndex.find(e.uid);
                 old == oldIndex.end() || oldMine == oldIndex.end() || old->second < oldMine->second) {
        return false;
      }
    }
    return true;
  }

  // The box of the live faces an attempt read (a cut's visitedBox, a failure's failedBox).
  Box3 boxOf(const std::vector<FaceId>& faces) const { return surface::facesBox(live, faces); }

  void rememberFailure(Record& r, const std::vector<FaceId>& visited) {
    r.failedBox = boxOf(visited);
    r.failedAt = revision;
    r.failureKeepable = true;
  }

  void undo(Record& r) {
    JZ_ASSERT(r.applied, "engine: undo of a placement that is not cut");
    noteEdit(r.uid, r.cut.touchedBox);
    for (const auto& f : r.cut.added) remove(find(f.v));
    for (const auto& f : r.cut.removed) add(f);
    r.applied = false;
  }

  // Re-applies a cut from its record (rollback of an undo): no geometry is recomputed.
  void redo(Record& r) {
    JZ_ASSERT(!r.applied, "engine: redo of a placement that is cut");
    noteEdit(r.uid, r.cut.touchedBox);
    for (const auto& f : r.cut.removed) remove(find(f.v));
    for (const auto& f : r.cut.added) add(f);
    r.applied = true;
    r.seq = nextSeq++;
  }

  // --- anchors ------------------------------------------------------------------------

  // The anchor's base face, or the live piece of it that holds the anchor's point. Cost: the
  // pieces of one base face (descendants index), never the mesh.
  // holeOwner receives, when the anchor's point lies in a hole, the uid of the placement
  // whose cut removed the surface there.
  SurfaceAnchor carry(const SurfaceAnchor& a, std::vector<FaceId>& visited, int& holeOwner) const {
    if (a.face < 0 || std::size_t(a.face) >= base.faceCount())
      throw Error(ErrorCode::InvalidArgument, "anchor face " + std::to_string(a.face) +
                                                  " is not a face of the mesh (" +
                                                  std::to_string(base.faceCount()) + " faces)");
    if (!live.isDeleted(a.face)) {
      visited.push_back(a.face);
      return a;
    }
    const auto bp = base.facePositions(a.face);
    const Vec3 point = base.pointAt(a.face, a.bary);
    const auto it = descendants.find(a.face);
    std::vector<FaceId> best;
    SurfaceAnchor bestAnchor{kInvalid, Vec3(0)};
    double bestD = std::numeric_limits<double>::max();
    if (it != descendants.end())
      for (FaceId f : it->second) {
        visited.push_back(f);
        const auto p = live.facePositions(f);
        if (p == bp) return {f, a.bary};  // the base face itself, given back by an undo
        Vec3 bary;
        const double d = glm::length(point - surface::closestPointOnTriangle(point, p[0], p[1], p[2], &bary));
        if (d < bestD) {
          bestD = d;
          best.assign(1, f);
          bestAnchor = {f, bary};
        } else if (d == bestD) {
          best.push_back(f);
        }
      }
    if (best.size() > 1) {  // on an edge between pieces: the canonically first piece decides
      surface::sortCanonically(live, best);
      const auto p = live.facePositions(best.front());
      Vec3 bary;
      surface::closestPointOnTriangle(point, p[0], p[1], p[2], &bary);
      bestAnchor = {best.front(), bary};
    }
    if (bestAnchor.face == kInvalid || bestD > 1e-9 * diagonal) {
      holeOwner = holeMaker(a.face, point);
      throw Error(ErrorCode::PatternDoesNotFit, "its anchor lies in a hole cut by an earlier placement");
    }
    return bestAnchor;
  }

  // The applied placement that removed a piece of base face f holding point and put no piece
  // back there (its hole), or -1. Only asked when a cut fails: costs the cuts' records.
  int holeMaker(FaceId f, const Vec3& point) const {
    const double tol = 1e-9 * diagonal;
    auto holds = [&](const CutData::Face& face) {
      if (face.source != f) return false;
      const Vec3 p0 = live.position(face.v[0]), p1 = live.position(face.v[1]), p2 = live.position(face.v[2]);
      return glm::length(point - surface::closestPointOnTriangle(point, p0, p1, p2)) <= tol;
    };
    for (const auto& [uid, rec] : records) {
      if (!rec->applied) continue;
      const auto& c = rec->cut;
      if (std::any_of(c.removed.begin(), c.removed.end(), holds) &&
          std::none_of(c.added.begin(), c.added.end(), holds))
        return uid;
    }
    return -1;
  }

  // Whether r can be cut on the base mesh (nothing cut before it): tells a placement that
  // fails on its own from one that an earlier cut is in the way of.
  bool fitsOnBase(const Record& r) {
    try {
      PlaceOptions po;
      po.up = r.up;
      po.modelDiagonal = diagonal;
      po.modelArea = baseArea;
      po.patterns = &patterns;
      const PreparedPlacement prep = preparePlacement(base, *r.valid, r.anchor, po);
      trim::CutOptions co;
      co.clearance = prep.clearance;
      co.fitChecked = true;
      trim::planCut(base, prep.chart, prep.patternInChart, co);
      return true;
    } catch (const Error&) {
      return false;
    }
  }

  // e, with the earlier placements (uids) that keep r from being cut named; r's status
  // records their document indices.
  Error blocked(Record& r, const Error& e, const std::set<int>& uids, const std::string& how,
                const std::map<int, std::size_t>& newIndex) {
    // In document order (uids are in creation order; a from-scratch run numbers them anew).
    std::vector<std::pair<std::size_t, int>> byIndex;
    for (int uid : uids) byIndex.emplace_back(newIndex.at(uid), uid);
    std::sort(byIndex.begin(), byIndex.end());
    std::vector<PlacementRef> names;
    for (const auto& [j, uid] : byIndex) {
      r.status.blockedBy.push_back(int(j));
      names.push_back({j, false, records.at(uid)->placement.pattern});
    }
    Error out = e;
    out.blockedBy(how, std::move(names));
    return out;
  }

  // r's placement as scene::validate left it: checked once per record; throws its error.
  const ValidPlacement& validated(Record& r, const Camera& camera) {
    if (!r.valid && !r.invalid) {
      try {
        r.valid = validate(r.placement, &camera);
      } catch (const Error& e) {
        r.invalid = e;
      }
    }
    if (r.invalid) throw *r.invalid;
    return *r.valid;
  }

  // --- one cut --------------------------------------------------------------------------

  // Cuts r into the live mesh. Returns the uids of placements later in the document whose
  // faces r's region reads (nothing is cut then: they must be undone first), or {} on
  // success. Throws jz::Error if r cannot be cut (the mesh is unchanged then).
  std::set<int> tryCut(Record& r, const std::map<int, std::size_t>& newIndex) {
    r.status.times = {};
    r.status.blockedBy.clear();
    r.failureKeepable = false;
    std::vector<FaceId> visited;
    PlaceOptions po;
    po.up = r.up;
    po.modelDiagonal = diagonal;
    po.modelArea = baseArea;
    po.visited = &visited;
    po.times = &r.status.times;
    po.patterns = &patterns;
    if (options.curveDistanceField)
      po.curveDistance = [this](const std::vector<Vec3>& curve) { return options.curveDistanceField(live, curve); };
    // Faces of placements later in the document are not there in a from-scratch run: if the
    // region reads any, those must be undone first, whether this cut would succeed or fail.
    std::set<int> later, readFrom;
    const std::size_t mine = newIndex.at(r.uid);
    auto laterOwners = [&] {
      for (FaceId f : visited) {
        const int o = owner[std::size_t(f)];
        if (o < 0 || o == r.uid) continue;
        readFrom.insert(o);
        if (const auto it = newIndex.find(o); it != newIndex.end() && it->second > mine) later.insert(o);
      }
    };
    PreparedPlacement prep;
    trim::CutPlan plan;
    int original = -1;   // a mirror partner: the uid of the original it mirrors
    Vec3 anchorPoint(0);  // the anchor's point on the live mesh
    bool named = false;  // the error names the placement in the way already
    r.status.laidOut = false;
    try {
      // An anchor in a hole of a later placement is not in a hole in a from-scratch run:
      // carry's failure, like every failure, is checked against the faces it read.
      const auto t0 = Clock::now();
      int holeOwner = -1;
      SurfaceAnchor a;
      try {
        a = carry(r.anchor, visited, holeOwner);
      } catch (const Error& e) {
        r.status.times.region += msSince(t0);
        if (holeOwner < 0) throw;
        // A later placement's hole is not there in a from-scratch run: undo it first.
        if (newIndex.at(holeOwner) > mine) return {holeOwner};
        named = true;
        throw blocked(r, e, {holeOwner}, "the hole of ", newIndex);
      }
      r.status.times.region += msSince(t0);
      anchorPoint = live.pointAt(a.face, a.bary);
      if (options.distanceField) po.distance = options.distanceField(live, live.pointAt(a.face, a.bary));
      prep = preparePlacement(live, *r.valid, a, po);
      r.status.laidOut = true;
      laterOwners();
      if (!later.empty()) return later;
      if (r.placement.mirrorOf) {
        named = true;  // the partner's own errors below say what is wrong
        original = mirrorTheOriginal(r, a, po.chartLimits, prep, newIndex, visited);
        named = false;
        laterOwners();  // a widened region reads more faces
        if (!later.empty()) return later;
      }
      const auto t1 = Clock::now();
      trim::CutOptions co;
      co.clearance = prep.clearance;
      co.fitChecked = true;
      plan = trim::planCut(live, prep.chart, prep.patternInChart, co);
      r.status.times.cdt += msSince(t1);
    } catch (const Error& e) {
      if (later.empty()) laterOwners();
      if (!later.empty()) return later;
      // Its region reached earlier cuts: if it fits without them, they are what is in the way.
      if (named || e.code() == ErrorCode::Internal) throw;
      if (readFrom.empty() || !fitsOnBase(r)) {
        rememberFailure(r, visited);  // it fails on its own: kept while what it read stays
        if (options.suggestScale && e.code() == ErrorCode::PatternDoesNotFit) {
          PlaceOptions bo;
          bo.up = r.up;
          bo.modelDiagonal = diagonal;
          bo.modelArea = baseArea;
          bo.patterns = &patterns;
          const ScaleSearch search = largestFittingScale(base, r.placement, r.anchor, bo);
          throw Error(e.code(), withScaleAdvice(e.message(), scaleAdvice(search, r.placement.scale)), e.context());
        }
        throw;
      }
      throw blocked(r, e, readFrom, "it can be cut on the uncut mesh; its region reaches the cut of ", newIndex);
    }

    // A partner depends on its original's layout: undoing the original undoes it (undoSet
    // follows dependsOn), so a re-cut original is always followed by a re-cut partner.
    if (original >= 0) readFrom.insert(original);
    weld(r, prep, plan, visited, readFrom);
    if (r.placement.hasPartner) {
      auto layout = std::make_shared<SurfaceLayout>(liftLayout(live, prep.chart, prep.patternInChart));
      layout->anchor = anchorPoint;
      layout->patternArea = prep.report.patternArea;
      r.cut.layout = std::move(layout);
    }
    return {};
  }

  // Mirror partner r: prep's pattern becomes the laid-out pattern of its original (the
  // placement before it, cut already) reflected in the plane (scene/mirror_layout.h,
  // useMirrorImage). visited receives the faces a widening reads. Returns the original's uid.
  // Throws when the original is not cut.
  int mirrorTheOriginal(const Record& r, const SurfaceAnchor& at, const ChartLimits& limits, PreparedPlacement& prep,
                        const std::map<int, std::size_t>& newIndex, std::vector<FaceId>& visited) const {
    const std::size_t mine = newIndex.at(r.uid);
    const Record* orig = nullptr;
    if (mine > 0)
      for (const auto& [uid, j] : newIndex)
        if (j + 1 == mine) orig = records.at(uid).get();
    if (!orig || !orig->placement.hasPartner)
      throw Error(ErrorCode::Internal, "engine: a mirror partner does not follow its original");
    if (!orig->applied || !orig->cut.layout)
      throw Error(ErrorCode::PatternDoesNotFit,
                  "its original is not cut, and a partner is the mirror image of its original's layout");
    const MirrorImage& plane = *r.placement.mirrorOf;
    useMirrorImage(live, *orig->cut.layout, plane.point, plane.normal, at, r.up,
                   r.placement.region.mode == RegionMode::Circle, limits, prep, visited);
    return orig->uid;
  }

  // Brings r's planned cut into the live mesh and records it (what undo and redo replay).
  void weld(Record& r, const PreparedPlacement& prep, const trim::CutPlan& plan, const std::vector<FaceId>& visited,
            const std::set<int>& readFrom) {
    auto t1 = Clock::now();
    CutData cut;
    cut.visitedBox = boxOf(visited);
    cut.dependsOn.assign(readFrom.begin(), readFrom.end());
    const auto& rep = plan.replacement;
    cut.removed.reserve(rep.remove.size());
    for (FaceId f : rep.remove) {
      cut.removed.push_back(faceData(f));
      for (const Vec3& q : live.facePositions(f)) cut.touchedBox.extend(q);
    }
    // New vertices first (they are never deleted, so ids stay valid), then the faces.
    const int planBase = int(live.vertexCount());
    std::vector<VertexId> newIds;
    {
      surface::MeshEditor ed(live);
      for (const Vec3& p : rep.newVertices) newIds.push_back(ed.addVertex(p));
    }
    auto vid = [&](VertexId v) { return v >= planBase ? newIds[std::size_t(v - planBase)] : v; };
    std::vector<CutData::Face> added;
    added.reserve(rep.newFaces.size());
    for (std::size_t i = 0; i < rep.newFaces.size(); ++i) {
      const auto& t = rep.newFaces[i];
      added.push_back({{vid(t[0]), vid(t[1]), vid(t[2])}, r.uid, source[std::size_t(rep.newFaceSource[i])]});
    }
    noteEdit(r.uid, cut.touchedBox);
    for (FaceId f : rep.remove) remove(f);
    std::size_t done = 0;
    try {
      for (auto& f : added) {
        const FaceId id = add(f);
        f.v = live.faceVertices(id);  // its canonical rotation, as findFace will be asked
        ++done;
      }
    } catch (const Error&) {
      // Leave the mesh as it was: take back what was added, give back what was removed.
      for (std::size_t i = 0; i < done; ++i) remove(find(added[i].v));
      for (const auto& f : cut.removed) add(f);
      throw Error(ErrorCode::Internal, "engine: the cut of pattern '" + r.placement.pattern +
                                           "' could not be stitched into the mesh (non-manifold)");
    }
    cut.added = std::move(added);
    r.cut = std::move(cut);
    r.applied = true;
    r.seq = nextSeq++;
    r.status.times.weld += msSince(t1);
    r.status.cut = true;
    r.status.failure.reset();
    r.status.report = prep.report;
    r.status.report.bandFaces = plan.bandFaces;
    double regionArea = 0;
    for (FaceId f : prep.chart.faces) regionArea += live.faceArea(f);
    r.status.report.regionShare = baseArea > 0 ? regionArea / baseArea : 0;
  }
};

Engine::Engine(surface::Mesh base, EngineOptions options) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.base = std::move(base);
  m.live = m.base;
  m.options = std::move(options);
  m.diagonal = m.base.bounds().diagonal();
  m.baseVertices = m.base.vertexCount();
  m.baseVertexUnused.assign(m.baseVertices, 1);
  for (std::size_t f = 0; f < m.base.faceCount(); ++f) {
    for (VertexId v : m.base.faceVertices(FaceId(f))) m.baseVertexUnused[std::size_t(v)] = 0;
    m.baseArea += m.base.faceArea(FaceId(f));
  }
  m.owner.assign(m.base.faceCount(), -1);
  m.source.resize(m.base.faceCount());
  for (std::size_t f = 0; f < m.base.faceCount(); ++f) m.source[f] = FaceId(f);
  surface::MeshEditor prepare(m.live);  // status flags once, not on the first edit
  // Room for the cuts to come, so that an edit does not pay for reallocating (copying) every
  // array of a large mesh when it crosses a capacity.
  m.live.reserveForEdits(m.base.faceCount() / 4 + 4096);
}
Engine::~Engine() = default;
Engine::Engine(Engine&&) noexcept = default;
Engine& Engine::operator=(Engine&&) noexcept = default;

namespace {

// One call of Engine::update, step by step: (1) match the old and the new placements,
// (2) undo what changed or went, (3) cut in document order what is not cut, (4) commit; a
// failure in (2) or (3) takes back everything the journal holds.
class UpdateRun {
 public:
  UpdateRun(Engine::Impl& m, const Scene& doc, const std::vector<SurfaceAnchor>& anchors)
      : m_(m), doc_(doc), anchors_(anchors), up_(doc.camera.screenUp()), oldOrder_(m.order) {
    for (std::size_t i = 0; i < oldOrder_.size(); ++i) oldIndex_[oldOrder_[i]] = i;
    m.edits.clear();  // the last update checked every kept failure against its own
    match();
  }

  UpdateStats run() {
    try {
      undoGone();
      cutInOrder();
    } catch (...) {
      rollback();
      throw;
    }
    commit();
    stats_.kept = doc_.placements.size() - stats_.recut;
    return stats_;
  }

 private:
  // The journal: what this update did, so that a failure can take it all back.
  struct Step {
    bool wasUndo;  // true: undo(r) (rolled back by redo with the saved cut), false: a cut
    int uid;
    CutData saved;
    PlacementStatus savedStatus;
  };

  bool same(const Record& r, std::size_t j) const {
    return r.placement == doc_.placements[j] && r.anchor == anchors_[j] && r.up == up_;
  }

  // 1. Match old and new placements by value (longest common subsequence): the matched ones
  //    are the placements this edit did not change.
  void match() {
    const std::size_t no = oldOrder_.size(), n = doc_.placements.size();
    std::vector<std::vector<int>> lcs(no + 1, std::vector<int>(n + 1, 0));
    for (std::size_t i = no; i-- > 0;)
      for (std::size_t j = n; j-- > 0;)
        lcs[i][j] = same(*m_.records.at(oldOrder_[i]), j) ? lcs[i + 1][j + 1] + 1
                                                          : std::max(lcs[i + 1][j], lcs[i][j + 1]);
    newOrder_.assign(n, -1);
    for (std::size_t i = 0, j = 0; i < no && j < n;) {
      if (same(*m_.records.at(oldOrder_[i]), j)) {
        newOrder_[j] = oldOrder_[i];
        matched_.insert(oldOrder_[i]);
        ++i, ++j;
      } else if (lcs[i + 1][j] >= lcs[i][j + 1]) {
        ++i;
      } else {
        ++j;
      }
    }
  }

  void undoSet(std::set<int> set) {
    // Close under "read faces of": a placement whose region read faces of one being undone
    // cut into them, so it goes first (and is re-cut later, in document order).
    for (bool grew = true; grew;) {
      grew = false;
      for (const auto& [uid, r] : m_.records) {
        if (!r->applied || set.count(uid)) continue;
        for (int d : r->cut.dependsOn)
          if (set.count(d)) {
            set.insert(uid);
            grew = true;
            break;
          }
      }
    }
    std::vector<Record*> rs;
    for (int uid : set)
      if (m_.records.at(uid)->applied) rs.push_back(m_.records.at(uid).get());
    std::sort(rs.begin(), rs.end(), [](const Record* a, const Record* b) { return a->seq > b->seq; });
    for (Record* r : rs) {
      m_.undo(*r);
      journal_.push_back({true, r->uid, r->cut, r->status});
      ++stats_.undone;
    }
  }

  // 2. Undo what changed or went (with what depends on it).
  void undoGone() {
    std::set<int> gone;
    for (int uid : oldOrder_)
      if (!matched_.count(uid)) gone.insert(uid);
    undoSet(gone);
  }

  // 3. Cut, in document order, what is not cut.
  void cutInOrder() {
    const std::size_t n = doc_.placements.size();
    for (std::size_t j = 0; j < n; ++j)
      if (newOrder_[j] < 0) {
        auto r = std::make_unique<Record>();
        r->uid = m_.nextUid++;
        r->placement = doc_.placements[j];
        r->anchor = anchors_[j];
        r->up = up_;
        newOrder_[j] = r->uid;
        created_.push_back(r->uid);
        m_.records.emplace(r->uid, std::move(r));
      }
    for (std::size_t j = 0; j < n; ++j) newIndex_[newOrder_[j]] = j;
    for (std::size_t j = 0; j < n; ++j) {
      Record& r = *m_.records.at(newOrder_[j]);
      if (r.applied) continue;
      if (m_.options.keepGoing && m_.options.keepFailures && m_.failureStillHolds(r, newIndex_, oldIndex_)) {
        ++stats_.failedKept;
        continue;
      }
      if (!cutOne(r, j)) continue;
      journal_.push_back({false, r.uid, {}, {}});
      ++stats_.recut;
      // Later placements whose regions read faces this cut replaced must see the new faces.
      std::set<int> stale;
      for (std::size_t k = j + 1; k < n; ++k) {
        const Record& q = *m_.records.at(newOrder_[k]);
        if (q.applied && overlaps(q.cut.visitedBox, r.cut.touchedBox)) stale.insert(q.uid);
      }
      if (!stale.empty()) undoSet(stale);
    }
  }

  // Placement j (record r): checked, then cut, undoing the later placements in its way first.
  // False when it cannot be cut (keepGoing: its status says why, naming it); strict, or for a
  // bug, the error leaves naming placement j.
  bool cutOne(Record& r, std::size_t j) {
    try {
      (void)m_.validated(r, doc_.camera);
      for (;;) {
        const std::set<int> later = m_.tryCut(r, newIndex_);
        if (later.empty()) return true;
        undoSet(later);  // they come after r: r must see the mesh without them
      }
    } catch (const Error& e) {
      Error named = e;
      named.atPlacement({j, false, r.placement.pattern});
      if (!m_.options.keepGoing || e.code() == ErrorCode::Internal) throw named;
      r.status.cut = false;
      r.status.failure = std::move(named);
      return false;
    }
  }

  // Take everything back, newest first: the live mesh and the records are as they were.
  // Failures met on the way were met on a mesh that is being taken back: tried again.
  void rollback() {
    for (auto& [uid, r] : m_.records) r->failureKeepable = false;
    for (auto it = journal_.rbegin(); it != journal_.rend(); ++it) {
      Record& r = *m_.records.at(it->uid);
      if (it->wasUndo) {
        if (r.applied) m_.undo(r);
        r.cut = it->saved;
        r.status = it->savedStatus;
        m_.redo(r);
      } else if (r.applied) {
        m_.undo(r);
      }
    }
    for (int uid : created_) m_.records.erase(uid);
  }

  // 4. Commit: forget placements that went; check each kept failure against what this
  //    update did after its turn, so the next update need only look at its own edits.
  void commit() {
    for (int uid : oldOrder_)
      if (!matched_.count(uid)) m_.records.erase(uid);
    for (int uid : newOrder_) {
      Record& r = *m_.records.at(uid);
      if (r.applied || !r.failureKeepable) continue;
      if (m_.failureStillHolds(r, newIndex_, oldIndex_))
        r.failedAt = m_.revision;
      else
        r.failureKeepable = false;
    }
    m_.order = newOrder_;
    m_.doc = doc_;
    m_.status.clear();
    for (int uid : m_.order) m_.status.push_back(m_.records.at(uid)->status);
  }

  Engine::Impl& m_;
  const Scene& doc_;
  const std::vector<SurfaceAnchor>& anchors_;
  const Vec3 up_;
  const std::vector<int> oldOrder_;
  std::map<int, std::size_t> oldIndex_, newIndex_;
  std::vector<int> newOrder_;  // uid per new placement (-1: none yet)
  std::set<int> matched_;
  std::vector<Step> journal_;
  std::vector<int> created_;
  UpdateStats stats_;
};

}  // namespace

UpdateStats Engine::update(const Scene& doc, const std::vector<SurfaceAnchor>& anchors) {
  const auto t0 = Clock::now();
  if (anchors.size() != doc.placements.size())
    throw Error(ErrorCode::InvalidArgument, "engine: one anchor per placement is needed");
  validate(doc.camera);  // each placement is checked at its turn (UpdateRun::cutOne)
  UpdateStats stats = UpdateRun(*impl_, doc, anchors).run();
  stats.ms = msSince(t0);
  return stats;
}

const surface::Mesh& Engine::base() const { return impl_->base; }
const surface::Mesh& Engine::live() const { return impl_->live; }

surface::Mesh Engine::exportMesh() const {
  const Impl& m = *impl_;
  return surface::compactedCopy(m.live, {}, nullptr, [&](VertexId v) {
    return std::size_t(v) < m.baseVertices && m.baseVertexUnused[std::size_t(v)];
  });
}

std::vector<surface::FaceId> Engine::exportFaceSource() const {
  const Impl& m = *impl_;
  std::vector<int> out;
  surface::compactedCopy(m.live, m.source, &out, [&](VertexId v) {
    return std::size_t(v) < m.baseVertices && m.baseVertexUnused[std::size_t(v)];
  });
  return out;
}

surface::FaceId Engine::sourceOf(surface::FaceId f) const {
  const Impl& m = *impl_;
  JZ_ASSERT(f >= 0 && std::size_t(f) < m.source.size() && !m.live.isDeleted(f), "engine: sourceOf a live face");
  return m.source[std::size_t(f)];
}

const std::vector<PlacementStatus>& Engine::status() const { return impl_->status; }
const Scene& Engine::document() const { return impl_->doc; }

int Engine::ownerOf(surface::FaceId f) const {
  const Impl& m = *impl_;
  if (f < 0 || std::size_t(f) >= m.owner.size() || m.live.isDeleted(f)) return -1;
  const int uid = m.owner[std::size_t(f)];
  if (uid < 0) return -1;
  const auto it = std::find(m.order.begin(), m.order.end(), uid);
  return it == m.order.end() ? -1 : int(it - m.order.begin());
}

std::uint64_t Engine::revision() const { return impl_->revision; }

std::optional<std::vector<FaceId>> Engine::facesChangedSince(std::uint64_t since) const {
  const Impl& m = *impl_;
  if (since < m.logBase || since > m.revision) return std::nullopt;
  return std::vector<FaceId>(m.changeLog.begin() + std::ptrdiff_t(since - m.logBase), m.changeLog.end());
}

}  // namespace jz::scene
