#pragma once
// Operations on the phases of a periodic stroke (Bourdev §5), exactly as the paper writes
// them. A phase is a position along the stroke's repeated pattern [output px of arc length];
// P is the pattern's period [output px], P > 0.
#include <vector>

namespace inkline::phase {

/// norm(h) = h − floor(h / P) · P: the phase in [0, P). A rounding that would give P
/// gives 0.
double norm(double h, double P);

/// diff(h0, h1) in [−P/2, P/2): the smallest value that, added to h0 and normalized, gives
/// h1: norm(h1 − h0) when below P/2, else norm(h1 − h0) − P.
double diff(double h0, double h1, double P);

/// avg(h0, w0, h1, w1) = norm(h0 + diff(h0, h1) · w1 / (w0 + w1)). Weights >= 0; two zero
/// weights give norm(h0).
double avg(double h0, double w0, double h1, double w1, double P);

/// A phase and its weight, for the average of many.
struct Weighted {
  double h = 0.0;
  double w = 1.0;
};

/// §5's running average of many: avg(avg(h0..h_{i−1}), Σ w_0..w_{i−1}, h_i, w_i). Exact when
/// all phases lie within a half period. Empty gives 0.
double avg(const std::vector<Weighted>& phases, double P);

/// pdist(h0, h1, d) = d + diff(norm(h0 + d), h1): the value closest to the arc-length
/// distance d that, added to h0 and normalized, gives h1.
double pdist(double h0, double h1, double d, double P);

}  // namespace inkline::phase
