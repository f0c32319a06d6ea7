/**
 * @file tsHyperstreamline.h
 * @brief Hyperstreamlines: lines tangent to one eigenvector field of a 3D
 * symmetric tensor field (thesis 6.3), and their evenly spaced placement in a
 * volume (Jobard and Lefer's method adapted to 3D, thesis 5.5.2).
 *
 * VTK-free. The field is a callable `bool field(const Vector3& p, Matrix3& t)`
 * that returns the interpolated tensor at p (false outside the domain). The
 * lines are integrated on the interpolated tensor, not on interpolated
 * eigenvectors: every Runge-Kutta stage decomposes the tensor at its own point.
 *
 * Integration: the embedded Dormand-Prince 5(4) pair with step-size control
 * on the local error (in world units), in arc length (the direction field is
 * unit length). Eigenvectors have no sign: every stage takes the sign closest
 * to the tangent at the start of the step, and a step whose chord would turn
 * back (negative dot product with that tangent) is rejected and halved, so
 * the tangent never reverses between consecutive points.
 *
 * Stop criteria, each a StopReason: leaving the domain (the step is halved
 * down to the minimum step first, so the line ends within a minimum step of
 * the boundary), a degenerate point (the chosen eigenvalue becomes repeated:
 * its relative eigenvalue gap, see RelativeGap(), falls below a threshold;
 * also approached by halving), the maximum length, the maximum number of
 * steps, the chosen eigenvalue leaving a range, (evenly spaced placement)
 * coming closer than a test distance to another line, and closed orbits.
 *
 * Closed orbits (Options::DetectClosedOrbits, on by default). An eigenvector
 * line may close on itself (the major lines around a vortex core): traced
 * on, it would wind round until the maximum length or number of steps. The
 * tolerance tau (Options::ClosedOrbitTolerance, world units) is a length at
 * the data's resolution, never a fixed world length: by default a tenth of
 * MaximumStep; vtkHyperstreamlines sets a tenth of the cell size, and
 * EvenlySpacedLines caps it at a tenth of its test distance. A direction of
 * a line has gone a meaningful arc length once it has taken ClosedOrbitSteps
 * steps, has been farther than 2 tau from its seed, and its tangent has
 * turned by ClosedOrbitTurning (half a turn; the turning is the sum of the
 * angles between the tangents of consecutive points). Every closed curve
 * turns by at least a full turn (Fenchel's theorem), so half a turn never
 * misses a closed orbit, while it excludes the start of the line. From then
 * on, after every accepted step:
 *
 * - ClosedOrbit: the step's chord passes within tau of the seed (the seed
 *   projects onto the chord; a seed beyond the chord's end is left to the
 *   next step, so the orbit is not cut short), with the tangent there
 *   (interpolated along the chord) parallel to the seed's tangent in the
 *   same sense of travel (cosine >= ClosedOrbitAlignment: eigenvectors have
 *   no sign, but a trajectory that returns to its seed returns with its own
 *   orientation). The line ends exactly at the seed (the direction's first
 *   point repeated: the polyline is closed), and the other direction, the
 *   same orbit, is not integrated (with Both, both report ClosedOrbit).
 *   Tested before the stop test and the maximum length of the same step.
 * - LimitCycle: the new point lies within tau of the direction's own earlier
 *   polyline, where the tangent is parallel in the same sense and from where
 *   the line has turned by ClosedOrbitTurning since (in effect a turn ago):
 *   the line winds onto a closed curve that misses its seed (a limit cycle,
 *   or a focus whose turns shrink below tau). It stops at that point, not
 *   closed; the other direction is traced as usual.
 *
 * Both tests are cheap: the seed test is O(1) per step, and the earlier
 * points of a direction are kept in a uniform grid hash (OrbitHistory, cells
 * of tau + MaximumStep / 2), so each new point looks only at the few points
 * in its 27 neighbouring cells. Both are deterministic and travel with the
 * integration state: a line continued elsewhere (HandedOver) detects what
 * the same tracer would have.
 */
#ifndef tsHyperstreamline_h
#define tsHyperstreamline_h

#include "tsSymmetricTensor.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <unordered_map>
#include <vector>

namespace tensorscope
{
namespace hyperstreamline
{

/// Which eigenvector field a line follows (eigenvalues sorted l1 >= l2 >= l3).
enum Eigenvector : int
{
  Major = 0,
  Medium = 1,
  Minor = 2
};

/// Why a line (one direction of it) ended.
enum StopReason : int
{
  NotIntegrated = 0,   ///< that direction was not traced (or the seed was rejected)
  OutOfDomain = 1,     ///< reached the boundary of the domain
  Degenerate = 2,      ///< the chosen eigenvalue became repeated (or the tensor vanished)
  MaximumLength = 3,   ///< reached the maximum length
  MaximumSteps = 4,    ///< reached the maximum number of steps
  EigenvalueRange = 5, ///< the chosen eigenvalue left the allowed range
  TooClose = 6,        ///< came closer than the test distance to another line (or itself)
  HandedOver = 7,      ///< entered a region this tracer does not own (a distributed
                       ///< data set's ghost cells): continued by its owner
  ClosedOrbit = 8,     ///< came back to its seed with the seed's tangent: a closed
                       ///< orbit, ended exactly at the seed (see the file comment)
  LimitCycle = 9,      ///< came back onto its own earlier turn away from the seed
                       ///< (spirals onto a limit cycle): stopped there
  BelowNoise = 10      ///< the deviator fell below Options::MinimumDeviator: its
                       ///< eigenvectors there are the noise's
};

/// Tangents count as parallel for closed-orbit detection when the cosine of
/// their angle, in the sense of travel, is at least this (8.1 degrees).
constexpr double ClosedOrbitAlignment = 0.99;
/// Turning (radians, the sum of the angles between consecutive tangents) a
/// direction must have done before it can close on its seed, and between an
/// earlier point and a new one for a limit cycle: half a turn.
constexpr double ClosedOrbitTurning = 3.14159265358979323846;
/// Steps a direction must have taken before it can close on its seed.
constexpr int ClosedOrbitSteps = 4;

/// Integration direction relative to the seed's eigenvector (canonical sign).
enum Direction : int
{
  Forward = 0,
  Backward = 1,
  Both = 2
};

/**
 * The relative gap of eigenvalue @p which of the sorted @p values: its
 * distance to the nearest other eigenvalue (l1 - l2 for the major, l2 - l3
 * for the minor, the smaller of both for the medium) over the deviator
 * magnitude |A| = sqrt(sum (l_i - mean)^2). The discriminant of eq. 2.22 is
 * the product of the three squared gaps; the gap computed here is the factor
 * of it that vanishes exactly when the followed eigenvector becomes
 * undefined (a major line does not care whether l2 = l3). Between 0 (repeated
 * or zero tensor) and sqrt(3/2).
 */
inline double RelativeGap(const Vector3& values, int which)
{
  const double mean = values.sum() / 3.0;
  const double magnitude = std::sqrt((values.array() - mean).square().sum());
  if (!(magnitude > 0.0))
  {
    return 0.0;
  }
  const double upper = values[0] - values[1], lower = values[1] - values[2];
  const double gap = which == Major ? upper : which == Minor ? lower : std::min(upper, lower);
  return gap / magnitude;
}

/// Integration parameters (lengths in world units).
struct Options
{
  int Field = Major;
  double InitialStep = 0.1;
  double MinimumStep = 1e-3;
  double MaximumStep = 1.0;
  /// Largest accepted local error of a step (world units).
  double Tolerance = 1e-5;
  /// Largest length of each direction; <= 0: unlimited.
  double MaximumLength = 0.0;
  int MaximumNumberOfSteps = 10000;
  /// Stop where RelativeGap() of the followed eigenvalue is below this.
  double DegenerateThreshold = 1e-2;
  /// Stop where the deviator's Frobenius norm is below this (BelowNoise):
  /// the signal-to-noise threshold of a noisy field; 0: never.
  double MinimumDeviator = 0.0;
  bool UseEigenvalueRange = false;
  double EigenvalueRange[2] = { 0.0, 1.0 };
  int IntegrationDirection = Both;
  /// Stop lines that close on their seed (ClosedOrbit) or wind onto an
  /// earlier turn of themselves (LimitCycle); see the file comment.
  bool DetectClosedOrbits = true;
  /// tau, the distance within which a line counts as back on its seed or on
  /// its earlier turn (world units); <= 0: a tenth of MaximumStep.
  double ClosedOrbitTolerance = 0.0;
};

/// tau of @p o (world units): Options::ClosedOrbitTolerance, or where that
/// is <= 0 a tenth of the largest step.
inline double ClosedOrbitTolerance(const Options& o)
{
  const double hMax = std::max(o.MaximumStep, std::max(o.MinimumStep, 1e-12));
  return o.ClosedOrbitTolerance > 0.0 ? o.ClosedOrbitTolerance : 0.1 * hMax;
}

/// The cell size of an OrbitHistory for @p tau and the largest step of @p o:
/// tau + MaximumStep / 2 (see OrbitHistory).
inline double OrbitHistoryCell(const Options& o, double tau)
{
  return tau + 0.5 * std::max(o.MaximumStep, std::max(o.MinimumStep, 1e-12));
}

/// One point of a line: position, decomposition there, tangent (the followed
/// eigenvector with the sign of travel along the polyline) and arc length
/// from the seed (negative on the backward part).
struct LinePoint
{
  Vector3 Position;
  EigenDecomposition Frame;
  Vector3 Tangent;
  double ArcLength = 0.0;
};

/// A traced line, ordered from its backward end through the seed to its
/// forward end.
struct Line
{
  std::vector<LinePoint> Points;
  StopReason BackwardReason = NotIntegrated;
  StopReason ForwardReason = NotIntegrated;
  /// False when the seed was outside the domain or degenerate.
  bool SeedValid = false;
  double Length() const
  {
    return this->Points.empty() ? 0.0 : this->Points.back().ArcLength - this->Points.front().ArcLength;
  }
};

/**
 * Uniform grid hash of line points for proximity queries (cells of a given
 * size; unbounded, keyed by the integer cell coordinates).
 */
class PointHash
{
public:
  explicit PointHash(double cell)
    : Cell(cell > 0.0 ? cell : 1.0)
  {
  }

  void Insert(const Vector3& p, int line, double arcLength)
  {
    this->Buckets[this->Key(this->Index(p))].push_back(static_cast<int>(this->Points.size()));
    this->Points.push_back(p);
    this->Lines.push_back(line);
    this->Arcs.push_back(arcLength);
  }

  /// Calls @p visit(position, line, arcLength) for points within @p radius
  /// (at most the cell size) of @p p until it returns true; returns whether it did.
  template <typename V>
  bool AnyWithin(const Vector3& p, double radius, V&& visit) const
  {
    const std::array<std::int64_t, 3> c = this->Index(p);
    const double r2 = radius * radius;
    for (std::int64_t dz = -1; dz <= 1; ++dz)
    {
      for (std::int64_t dy = -1; dy <= 1; ++dy)
      {
        for (std::int64_t dx = -1; dx <= 1; ++dx)
        {
          auto it = this->Buckets.find(this->Key({ { c[0] + dx, c[1] + dy, c[2] + dz } }));
          if (it == this->Buckets.end())
          {
            continue;
          }
          for (int id : it->second)
          {
            if ((this->Points[id] - p).squaredNorm() < r2 &&
              visit(this->Points[id], this->Lines[id], this->Arcs[id]))
            {
              return true;
            }
          }
        }
      }
    }
    return false;
  }

  /// Distance from @p p to the nearest stored point, if closer than the cell size.
  double NearestDistance(const Vector3& p) const
  {
    double best = std::numeric_limits<double>::infinity();
    this->AnyWithin(p, this->Cell, [&](const Vector3& q, int, double) {
      best = std::min(best, (q - p).norm());
      return false;
    });
    return best;
  }

  std::size_t Size() const { return this->Points.size(); }

private:
  std::array<std::int64_t, 3> Index(const Vector3& p) const
  {
    return { { static_cast<std::int64_t>(std::floor(p[0] / this->Cell)),
      static_cast<std::int64_t>(std::floor(p[1] / this->Cell)),
      static_cast<std::int64_t>(std::floor(p[2] / this->Cell)) } };
  }
  static std::uint64_t Key(const std::array<std::int64_t, 3>& c)
  {
    const std::uint64_t m = (std::uint64_t(1) << 21) - 1;
    return ((std::uint64_t(c[0]) & m) << 42) | ((std::uint64_t(c[1]) & m) << 21) |
      (std::uint64_t(c[2]) & m);
  }

  double Cell;
  std::unordered_map<std::uint64_t, std::vector<int>> Buckets;
  std::vector<Vector3> Points;
  std::vector<int> Lines;
  std::vector<double> Arcs;
};

/**
 * The points one direction of a line has passed, for the LimitCycle test
 * (file comment): position, tangent in the sense of travel and turning so
 * far, in a PointHash whose cells (tau + MaximumStep / 2) are large enough
 * that a point within tau of the chord between two consecutive entries finds
 * the nearer end of that chord among the points of its 27 neighbouring cells.
 * An entry enters the hash only once the line has turned by
 * ClosedOrbitTurning past it (before, no point can return to it), so a line
 * that does not turn costs one stored entry per point and no lookup.
 */
class OrbitHistory
{
public:
  struct Entry
  {
    Vector3 Position = Vector3::Zero();
    Vector3 Tangent = Vector3::Zero(); ///< unit, in the sense of travel
    double Turning = 0.0;              ///< of the direction, up to this point
  };

  explicit OrbitHistory(double cell = 1.0)
    : Hash(cell)
    , Cell(cell > 0.0 ? cell : 1.0)
  {
  }

  /// Appends @p entry (its turning at least that of the entries before).
  void Add(const Entry& entry) { this->Entries.push_back(entry); }
  const std::vector<Entry>& GetEntries() const { return this->Entries; }
  double GetCell() const { return this->Cell; }

  /**
   * True when @p point lies within @p tau (at most the cell size minus half
   * the longest chord) of the polyline through the entries, on a chord where
   * the interpolated tangent is parallel to the point's in the same sense
   * (cosine >= ClosedOrbitAlignment) and from whose later end the line has
   * turned by at least ClosedOrbitTurning. Entry 0 is the seed: a point
   * that comes back to it from behind is left to the ClosedOrbit test.
   */
  bool Returns(const Entry& point, double tau)
  {
    // Admit the entries the line has turned past by ClosedOrbitTurning (the
    // turning only grows along the line: the same entries whatever the
    // order of queries and copies).
    const double admit = point.Turning - ClosedOrbitTurning;
    while (this->Admitted < this->Entries.size() && this->Entries[this->Admitted].Turning <= admit)
    {
      const Entry& e = this->Entries[this->Admitted];
      this->Hash.Insert(e.Position, static_cast<int>(this->Admitted), e.Turning);
      ++this->Admitted;
    }
    if (this->Admitted == 0)
    {
      return false;
    }
    const int n = static_cast<int>(this->Entries.size());
    return this->Hash.AnyWithin(point.Position, this->Cell, [&](const Vector3&, int i, double) {
      for (int j = i - 1; j <= i; ++j) // the chords (j, j + 1) that end at entry i
      {
        if (j < 0 || j + 1 >= n)
        {
          continue;
        }
        const Entry& a = this->Entries[j];
        const Entry& b = this->Entries[j + 1];
        if (point.Turning - b.Turning < ClosedOrbitTurning)
        {
          continue;
        }
        const Vector3 d = b.Position - a.Position;
        const double dd = d.squaredNorm();
        const double along = dd > 0.0 ? (point.Position - a.Position).dot(d) / dd : 0.0;
        if (j == 0 && along <= 0.0)
        {
          continue; // back at the seed (entry 0) from behind: the seed test decides
        }
        const double u = std::min(1.0, std::max(0.0, along));
        if ((a.Position + u * d - point.Position).norm() > tau)
        {
          continue;
        }
        const Vector3 tangent = (1.0 - u) * a.Tangent + u * b.Tangent;
        if (tangent.dot(point.Tangent) >= ClosedOrbitAlignment * tangent.norm())
        {
          return true;
        }
      }
      return false;
    });
  }

private:
  PointHash Hash;
  double Cell;
  std::vector<Entry> Entries;
  std::size_t Admitted = 0; ///< entries [0, Admitted) are in Hash
};

/**
 * Where one direction of a line stands after an accepted step: enough to
 * continue it elsewhere (on the piece of a distributed data set that owns the
 * next region) exactly as the same tracer would have gone on.
 */
struct IntegrationState
{
  Vector3 Position = Vector3::Zero();  ///< the last accepted point
  Vector3 Direction = Vector3::Zero(); ///< unit tangent there, in the sense of travel
  double Step = 0.0;                   ///< the step to try next (world units)
  double Length = 0.0;                 ///< arc length integrated so far (unsigned)
  int Steps = 0;                       ///< accepted steps so far
  // Closed-orbit detection (file comment).
  Vector3 Seed = Vector3::Zero();          ///< where this direction started
  Vector3 SeedDirection = Vector3::Zero(); ///< unit tangent there, in the sense of travel
  double Turning = 0.0;                    ///< sum of the angles between consecutive tangents
  bool LeftSeed = false;                   ///< has been farther than 2 tau from the seed
  OrbitHistory History;                    ///< the points so far (LimitCycle)
};

/**
 * Tracer of lines in the field @p F (a callable bool(const Vector3&, Matrix3&)).
 * Const and reentrant when the field callable is: one Tracer per thread.
 */
template <typename F>
class Tracer
{
public:
  /// Optional stop test: called with each new point, its signed arc length
  /// and its tangent in the sense of travel; returns true when the line must
  /// stop there (TooClose).
  using StopTest = std::function<bool(const Vector3&, double, const Vector3&)>;
  /// Optional ownership test: true when a point lies where another tracer
  /// must continue (ghost cells of a distributed piece). Checked at the seed
  /// and before every step; a line stops there with HandedOver.
  using LeaveTest = std::function<bool(const Vector3&)>;

  Tracer(F& field, const Options& options)
    : Field(field)
    , Opt(options)
  {
    this->Tau = ClosedOrbitTolerance(this->Opt);
  }

  void SetLeaveTest(const LeaveTest& leave) { this->Leave = leave; }

  const Options& GetOptions() const { return this->Opt; }

  /// tau of closed-orbit detection, world units (Options::ClosedOrbitTolerance).
  double GetClosedOrbitTolerance() const { return this->Tau; }
  /// Lowers tau to at most @p cap (EvenlySpacedLines: a tenth of its test distance).
  void CapClosedOrbitTolerance(double cap)
  {
    if (cap > 0.0)
    {
      this->Tau = std::min(this->Tau, cap);
    }
  }

  /// Evaluates the decomposition at @p p; false outside the domain.
  bool Sample(const Vector3& p, EigenDecomposition& frame)
  {
    Matrix3 t;
    if (!this->Field(p, t))
    {
      return false;
    }
    frame = Decompose(t);
    return true;
  }

  /// True when @p frame is usable: followed eigenvalue not repeated and in range.
  StopReason Check(const EigenDecomposition& frame) const
  {
    if (this->Opt.MinimumDeviator > 0.0)
    {
      const double mean = frame.Values.sum() / 3.0;
      if (!((frame.Values.array() - mean).matrix().norm() >= this->Opt.MinimumDeviator))
      {
        return BelowNoise;
      }
    }
    if (!(RelativeGap(frame.Values, this->Opt.Field) >= this->Opt.DegenerateThreshold))
    {
      return Degenerate;
    }
    if (this->Opt.UseEigenvalueRange)
    {
      const double l = frame.Values[this->Opt.Field];
      if (l < this->Opt.EigenvalueRange[0] || l > this->Opt.EigenvalueRange[1])
      {
        return EigenvalueRange;
      }
    }
    return NotIntegrated; // fine
  }

  /**
   * The whole line through @p seed. @p stop (may be empty) is consulted at
   * every new point. Directions follow Options::IntegrationDirection; the
   * forward direction is the seed's eigenvector with its canonical sign.
   * @p ends, when given, receives the states where the backward (ends[0])
   * and forward (ends[1]) directions stopped (to continue them elsewhere).
   * A closed orbit (ClosedOrbit, traced by the backward direction when both
   * are asked for) is the orbit once: its first and last points are the
   * seed, and with Both directions both reasons are ClosedOrbit.
   */
  Line Trace(const Vector3& seed, const StopTest& stop = StopTest(), IntegrationState* ends = nullptr)
  {
    Line line;
    EigenDecomposition frame;
    if (!this->Sample(seed, frame))
    {
      line.BackwardReason = line.ForwardReason = OutOfDomain;
      return line;
    }
    const StopReason bad = this->Check(frame);
    if (bad != NotIntegrated)
    {
      line.BackwardReason = line.ForwardReason = bad;
      return line;
    }
    if (this->Leave && this->Leave(seed))
    {
      line.BackwardReason = line.ForwardReason = HandedOver;
      return line;
    }
    line.SeedValid = true;
    const Vector3 e = frame.Vectors.col(this->Opt.Field);
    std::vector<LinePoint> backward, forward;
    IntegrationState states[2] = { this->Start(seed, -e), this->Start(seed, e) };
    const int direction = this->Opt.IntegrationDirection;
    if (direction != Forward)
    {
      line.BackwardReason = this->Continue(states[0], -1.0, backward, stop);
    }
    if (line.BackwardReason == ClosedOrbit)
    {
      // The forward direction would trace the same orbit.
      line.ForwardReason = direction == Both ? ClosedOrbit : NotIntegrated;
    }
    else if (direction != Backward)
    {
      line.ForwardReason = this->Continue(states[1], 1.0, forward, stop);
      if (line.ForwardReason == ClosedOrbit && direction == Both && line.BackwardReason != HandedOver)
      {
        // The orbit runs through the backward part again: keep it once (a
        // backward direction handed over is decided where it ends).
        backward.clear();
        line.BackwardReason = ClosedOrbit;
      }
    }
    if (ends)
    {
      ends[0] = states[0];
      ends[1] = states[1];
    }
    line.Points.reserve(backward.size() + forward.size() + 1);
    for (auto it = backward.rbegin(); it != backward.rend(); ++it)
    {
      it->Tangent = -it->Tangent; // along the polyline
      line.Points.push_back(*it);
    }
    LinePoint start;
    start.Position = seed;
    start.Frame = frame;
    start.Tangent = e;
    start.ArcLength = 0.0;
    line.Points.push_back(start);
    line.Points.insert(line.Points.end(), forward.begin(), forward.end());
    return line;
  }

  /// The state of a direction that has not taken a step yet.
  IntegrationState Start(const Vector3& seed, const Vector3& direction) const
  {
    const double hMin = std::max(this->Opt.MinimumStep, 1e-12);
    const double hMax = std::max(this->Opt.MaximumStep, hMin);
    IntegrationState state;
    state.Position = seed;
    state.Direction = direction.normalized();
    state.Step = std::min(std::max(this->Opt.InitialStep, hMin), hMax);
    state.Seed = seed;
    state.SeedDirection = state.Direction;
    if (this->Opt.DetectClosedOrbits)
    {
      state.History = this->NewHistory();
      state.History.Add({ seed, state.Direction, 0.0 });
    }
    return state;
  }

  /// An empty OrbitHistory for this tracer's tau and steps.
  OrbitHistory NewHistory() const { return OrbitHistory(OrbitHistoryCell(this->Opt, this->Tau)); }

  /**
   * Goes on from @p state (updated to the last accepted point) and appends
   * the new points to @p out: Dormand-Prince 5(4), first same as last. A
   * line continued from the state another tracer stopped at (HandedOver)
   * takes the same steps that tracer would have taken, and detects the same
   * closed orbits (the state carries the seed, the turning and the history).
   */
  StopReason Continue(
    IntegrationState& state, double sign, std::vector<LinePoint>& out, const StopTest& stop)
  {
    // Dormand-Prince coefficients (the stage nodes c follow from the rows of a).
    static const double a[7][6] = { { 0, 0, 0, 0, 0, 0 }, { 1.0 / 5, 0, 0, 0, 0, 0 },
      { 3.0 / 40, 9.0 / 40, 0, 0, 0, 0 }, { 44.0 / 45, -56.0 / 15, 32.0 / 9, 0, 0, 0 },
      { 19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729, 0, 0 },
      { 9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656, 0 },
      { 35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84 } };
    // error weights: 5th-order b minus 4th-order b*
    static const double e[7] = { 71.0 / 57600, 0, -71.0 / 16695, 71.0 / 1920, -17253.0 / 339200,
      22.0 / 525, -1.0 / 40 };
    const Options& o = this->Opt;
    const double hMin = std::max(o.MinimumStep, 1e-12);
    const double hMax = std::max(o.MaximumStep, hMin);
    double h = std::min(std::max(state.Step, hMin), hMax);
    Vector3 p = state.Position;
    Vector3 k[7];
    k[0] = state.Direction;
    double length = state.Length;
    int steps = state.Steps;
    double turning = state.Turning;
    bool leftSeed = state.LeftSeed;
    const bool orbits = o.DetectClosedOrbits;
    const double tau = this->Tau;
    // The step tried when the domain's edge was first met (kept in the state
    // so that a continuation elsewhere starts with it, not the halved one).
    double hBeforeEdge = -1.0;
    EigenDecomposition frames[7];
    auto save = [&](double next) {
      state.Position = p;
      state.Direction = k[0];
      state.Step = next;
      state.Length = length;
      state.Steps = steps;
      state.Turning = turning;
      state.LeftSeed = leftSeed;
    };
    for (;;)
    {
      if (this->Leave && this->Leave(p))
      {
        save(h);
        return HandedOver;
      }
      if (steps >= o.MaximumNumberOfSteps)
      {
        save(h);
        return MaximumSteps;
      }
      bool clipped = false;
      if (o.MaximumLength > 0.0 && length + h >= o.MaximumLength)
      {
        h = o.MaximumLength - length;
        clipped = true;
        if (h <= 0.0)
        {
          save(hMin);
          return MaximumLength;
        }
      }
      const Vector3 reference = k[0];
      // Stages 2..7 (stage 7 at the new point gives the error and the next k1).
      bool outside = false;
      Vector3 next = p;
      for (int s = 1; s < 7 && !outside; ++s)
      {
        Vector3 q = p;
        for (int j = 0; j < s; ++j)
        {
          if (a[s][j] != 0.0)
          {
            q += h * a[s][j] * k[j];
          }
        }
        if (s == 6)
        {
          next = q;
        }
        if (!this->Sample(q, frames[s]))
        {
          outside = true;
          break;
        }
        Vector3 v = frames[s].Vectors.col(o.Field);
        k[s] = v.dot(reference) < 0.0 ? Vector3(-v) : v;
      }
      if (outside)
      {
        if (hBeforeEdge < 0.0)
        {
          hBeforeEdge = h;
        }
        if (h > hMin)
        {
          h = std::max(hMin, 0.5 * h);
          continue;
        }
        save(hBeforeEdge);
        return OutOfDomain;
      }
      Vector3 err = Vector3::Zero();
      for (int s = 0; s < 7; ++s)
      {
        err += e[s] * k[s];
      }
      const double error = h * err.norm();
      const bool turnsBack = (next - p).dot(reference) <= 0.0;
      const StopReason bad = this->Check(frames[6]);
      if ((error > o.Tolerance || turnsBack || bad != NotIntegrated) && h > hMin)
      {
        // Reject: shrink (on the error estimate, or halve to approach a
        // degenerate point / a turn).
        double factor = 0.5;
        if (error > o.Tolerance && !turnsBack && bad == NotIntegrated)
        {
          factor = std::max(0.1, 0.9 * std::pow(o.Tolerance / error, 0.2));
        }
        h = std::max(hMin, factor * h);
        continue;
      }
      if (turnsBack)
      {
        save(h);
        return Degenerate; // the direction field folds back even at the smallest step
      }
      if (bad != NotIntegrated)
      {
        save(h);
        return bad;
      }
      // Accept.
      const double turn = std::acos(std::min(1.0, std::max(-1.0, k[0].dot(k[6]))));
      double u = 0.0;
      if (orbits && leftSeed && steps + 1 >= ClosedOrbitSteps &&
        turning + turn >= ClosedOrbitTurning && this->PassesSeed(state, p, next, k[0], k[6], u))
      {
        // ClosedOrbit: end exactly at the seed, u h along this step.
        length += u * h;
        ++steps;
        turning += u * turn;
        LinePoint closing;
        closing.Position = state.Seed;
        if (!this->Sample(state.Seed, closing.Frame))
        {
          closing.Frame = frames[6];
        }
        closing.Tangent = state.SeedDirection;
        closing.ArcLength = sign * length;
        out.push_back(closing);
        p = state.Seed;
        k[0] = state.SeedDirection;
        save(h);
        return ClosedOrbit;
      }
      length += h;
      ++steps;
      turning += turn;
      p = next;
      k[0] = k[6];
      hBeforeEdge = -1.0;
      LinePoint point;
      point.Position = p;
      point.Frame = frames[6];
      point.Tangent = k[6];
      point.ArcLength = sign * length;
      if (stop && stop(p, point.ArcLength, k[6]))
      {
        save(h);
        return TooClose;
      }
      out.push_back(point);
      const double grow = error > 0.0 ? 0.9 * std::pow(o.Tolerance / error, 0.2) : 5.0;
      h = std::min(hMax, std::max(hMin, h * std::min(5.0, std::max(0.2, grow))));
      if (orbits)
      {
        const OrbitHistory::Entry entry{ p, k[6], turning };
        if (state.History.Returns(entry, tau))
        {
          save(h);
          return LimitCycle;
        }
        state.History.Add(entry);
        leftSeed = leftSeed || (p - state.Seed).norm() > 2.0 * tau;
      }
      save(h);
      if (clipped)
      {
        return MaximumLength;
      }
    }
  }

private:
  /**
   * True when the step from @p p to @p next (tangents @p t0, @p t1 in the
   * sense of travel) passes within tau of the seed of @p state (the seed
   * projects onto the chord, or lies behind p), its tangent there
   * (interpolated along the chord) parallel to the seed's in the same sense;
   * @p u receives where along the chord (0 at p, 1 at next). A seed beyond
   * next is left to the next step, so that the line ends at the seed without
   * cutting the orbit short.
   */
  bool PassesSeed(const IntegrationState& state, const Vector3& p, const Vector3& next,
    const Vector3& t0, const Vector3& t1, double& u) const
  {
    const Vector3 d = next - p;
    const double dd = d.squaredNorm();
    u = dd > 0.0 ? (state.Seed - p).dot(d) / dd : 0.0;
    if (u > 1.0)
    {
      return false; // the seed is still ahead: the next step passes it
    }
    u = std::max(u, 0.0);
    if ((p + u * d - state.Seed).norm() > this->Tau)
    {
      return false;
    }
    const Vector3 tangent = (1.0 - u) * t0 + u * t1;
    return tangent.dot(state.SeedDirection) >= ClosedOrbitAlignment * tangent.norm();
  }

  F& Field;
  Options Opt;
  LeaveTest Leave;
  double Tau = 0.0; ///< closed-orbit tolerance (world units)
};

/// Parameters of the evenly spaced placement.
struct SeedingOptions
{
  /// d_sep: the distance between neighbouring lines (world units).
  double Separation = 0.1;
  /// d_test / d_sep: a line stops when closer than d_test to another line.
  double TestRatio = 0.5;
  /// Bounds (xmin xmax ymin ymax zmin zmax) of the domain, for the lattice
  /// of fallback seeds that fills regions the candidates did not reach.
  double Bounds[6] = { 0, 1, 0, 1, 0, 1 };
  /// Lines shorter than this are discarded (world units).
  double MinimumLength = 0.0;
};

/**
 * Evenly spaced hyperstreamlines in a volume: Jobard and Lefer's method
 * (1997) adapted to 3D (thesis 5.5.2). Sequential by nature (each line
 * depends on all lines before it), hence deterministic.
 *
 * A uniform grid hash (cells of d_sep) holds the points of the lines traced
 * so far. A line stops when it comes closer than d_test to another line, or
 * to a part of itself more than 3 d_sep of arc length away. With closed-orbit
 * detection on (Options::DetectClosedOrbits), the tracer's tau is capped at
 * d_test / 10, and a line that comes back along its own start (its points
 * within 3 d_sep of arc length from the seed), in its own sense of travel
 * (positive dot product of the tangents) and with the seed still ahead of
 * it, is not stopped there: it goes on until it closes on its seed
 * (ClosedOrbit) or passes the seed, and is then stopped as before. So closed
 * orbits come out closed, each the orbit once.
 * Lines are processed first in first out: from every point of a line, four
 * candidate seeds at distance d_sep along plus and minus the two other
 * eigenvectors are tried; a candidate at least d_sep (up to 1 %) from every
 * line starts a new line. When the queue runs dry, a lattice of spacing
 * d_sep over the bounds supplies further candidates (regions that no
 * candidate reached, e.g. behind degenerate curves), so that no gap wider
 * than about 2 d_sep remains. @p initialSeeds are tried first (the centre of
 * the bounds when empty).
 */
template <typename F>
std::vector<Line> EvenlySpacedLines(Tracer<F>& tracer, const SeedingOptions& seeding,
  const std::vector<Vector3>& initialSeeds, int field,
  const std::function<bool()>& abort = std::function<bool()>())
{
  std::vector<Line> lines;
  const double dsep = seeding.Separation;
  const double dtest = seeding.TestRatio * dsep;
  PointHash hash(dsep);
  const double loopWindow = 3.0 * dsep;
  const bool orbits = tracer.GetOptions().DetectClosedOrbits;
  if (orbits)
  {
    tracer.CapClosedOrbitTolerance(0.1 * dtest);
  }
  auto isFree = [&](const Vector3& candidate) {
    return !hash.AnyWithin(candidate, 0.99 * dsep, [](const Vector3&, int, double) { return true; });
  };
  // Trace one line from a seed; keep it when long enough.
  auto tryLine = [&](const Vector3& seed) -> bool {
    if (!isFree(seed))
    {
      return false;
    }
    // The line's own points; their ids index ownTangents (the seed: -1).
    PointHash own(dsep);
    std::vector<Vector3> ownTangents;
    own.Insert(seed, -1, 0.0);
    auto stop = [&](const Vector3& p, double s, const Vector3& t) {
      if (hash.AnyWithin(p, dtest, [](const Vector3&, int, double) { return true; }))
      {
        return true;
      }
      const bool seedAhead = orbits && (seed - p).dot(t) > 0.0;
      if (own.AnyWithin(p, dtest, [&](const Vector3&, int id, double arc) {
            if (std::abs(arc - s) <= loopWindow)
            {
              return false; // its own neighbourhood along the line
            }
            // Back along its own start towards the seed, in the same sense:
            // the closed-orbit test decides.
            const bool returning =
              seedAhead && std::abs(arc) <= loopWindow && (id < 0 || ownTangents[id].dot(t) > 0.0);
            return !returning;
          }))
      {
        return true;
      }
      own.Insert(p, static_cast<int>(ownTangents.size()), s);
      ownTangents.push_back(t);
      return false;
    };
    Line line = tracer.Trace(seed, stop);
    if (!line.SeedValid || line.Points.size() < 2 || line.Length() < seeding.MinimumLength)
    {
      return false;
    }
    const int id = static_cast<int>(lines.size());
    for (const LinePoint& q : line.Points)
    {
      hash.Insert(q.Position, id, q.ArcLength);
    }
    lines.push_back(std::move(line));
    return true;
  };
  const int other1 = field == Major ? Medium : Major;
  const int other2 = field == Minor ? Medium : Minor;
  std::size_t processed = 0;
  auto drain = [&]() {
    while (processed < lines.size())
    {
      if (abort && abort())
      {
        return false;
      }
      // Copy: tryLine appends to lines (and may reallocate).
      const std::vector<LinePoint> points = lines[processed].Points;
      ++processed;
      for (const LinePoint& q : points)
      {
        for (int axis : { other1, other2 })
        {
          for (double side : { 1.0, -1.0 })
          {
            tryLine(q.Position + side * dsep * q.Frame.Vectors.col(axis));
          }
        }
      }
    }
    return true;
  };
  std::vector<Vector3> seeds = initialSeeds;
  const double* b = seeding.Bounds;
  if (seeds.empty())
  {
    seeds.emplace_back(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
  }
  for (const Vector3& s : seeds)
  {
    tryLine(s);
    if (!drain())
    {
      return lines;
    }
  }
  // Fallback lattice (cell centres of spacing d_sep).
  int n[3];
  for (int i = 0; i < 3; ++i)
  {
    n[i] = std::max(1, static_cast<int>(std::floor((b[2 * i + 1] - b[2 * i]) / dsep)));
  }
  for (int kz = 0; kz < n[2]; ++kz)
  {
    for (int ky = 0; ky < n[1]; ++ky)
    {
      for (int kx = 0; kx < n[0]; ++kx)
      {
        const Vector3 s(b[0] + (b[1] - b[0]) * (kx + 0.5) / n[0],
          b[2] + (b[3] - b[2]) * (ky + 0.5) / n[1], b[4] + (b[5] - b[4]) * (kz + 0.5) / n[2]);
        if (tryLine(s) && !drain())
        {
          return lines;
        }
      }
    }
  }
  return lines;
}

} // namespace hyperstreamline
} // namespace tensorscope

#endif
