#include "controllers/crazyflie/trajectory.h"

#include <cmath>

namespace pg::cf {
namespace {

// value and first two derivatives of sum c_k u^k at u
void Poly(const std::array<double, 8>& c, double u, double& p, double& v,
          double& a) {
  p = v = a = 0;
  double uk = 1;  // u^k
  for (int k = 0; k < 8; ++k) {
    p += c[k] * uk;
    if (k + 1 < 8) v += (k + 1) * c[k + 1] * uk;
    if (k + 2 < 8) a += (k + 2) * (k + 1) * c[k + 2] * uk;
    uk *= u;
  }
}

void EvalPiece(const TrajectoryPiece& piece, double u, double s, double pos[4],
               double vel[4], double acc[4]) {
  // poly4d_stretchtime by s: p(t / s), derivatives over s and s^2
  for (int a = 0; a < 4; ++a) {
    Poly(piece.c[a], u, pos[a], vel[a], acc[a]);
    vel[a] /= s;
    acc[a] /= s * s;
  }
}

}  // namespace

void PiecewiseTrajectory::Eval(double t, double pos[4], double vel[4],
                               double acc[4]) const {
  double local = t - t_begin;
  bool found = false;
  for (const TrajectoryPiece& piece : pieces) {
    if (local <= piece.duration * timescale) {
      EvalPiece(piece, local / timescale, timescale, pos, vel, acc);
      found = true;
      break;
    }
    local -= piece.duration * timescale;
  }
  if (!found) {
    EvalPiece(pieces.back(), pieces.back().duration, 1.0, pos, vel, acc);
    for (int a = 0; a < 4; ++a) vel[a] = acc[a] = 0.0;
  }
  // traj_eval_transform: rotate about z by the yaw shift, then shift
  const double r = std::atan2(std::sin(shift_yaw), std::cos(shift_yaw));
  const double c = std::cos(r), s = std::sin(r);
  for (double* v : {pos, vel, acc}) {
    const double x = c * v[0] - s * v[1], y = s * v[0] + c * v[1];
    v[0] = x;
    v[1] = y;
  }
  pos[3] += r;
  for (int k = 0; k < 3; ++k) pos[k] += shift[k];
}

bool ReadPieces(const std::vector<float>& memory, int offset, int n_pieces,
                std::vector<TrajectoryPiece>& out) {
  if (offset < 0 || offset % 4 != 0 || n_pieces < 1) return false;
  const long end = offset + static_cast<long>(n_pieces) * kTrajectoryPieceBytes;
  if (end > static_cast<long>(memory.size()) * 4) return false;
  out.clear();
  const float* f = memory.data() + offset / 4;
  for (int i = 0; i < n_pieces; ++i, f += kTrajectoryPieceBytes / 4) {
    TrajectoryPiece piece;
    for (int a = 0; a < 4; ++a)
      for (int k = 0; k < 8; ++k) piece.c[a][k] = f[8 * a + k];
    piece.duration = f[32];
    out.push_back(piece);
  }
  return true;
}

}  // namespace pg::cf
