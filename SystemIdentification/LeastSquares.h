#ifndef RAPTOR_LEAST_SQUARES_H
#define RAPTOR_LEAST_SQUARES_H

#include <vector>

#include "BaseParameters.h"
#include "ObservationRows.h"

namespace RAPTOR {

/// A linear least-squares estimate with its statistics.
///   estimate, standard_error  dim p
///   covariance                p x p
///   residual_std              dim nv: the residual's standard deviation on each DOF's rows
struct LinearFit {
    VecX estimate;
    VecX standard_error;
    MatX covariance;
    VecX residual_std;
    int rows = 0;
};

/// min_x sum_r w_r (A_r x - b_r)^2 by Householder QR. Unweighted: w = 1, covariance
/// s^2 (A^T A)^-1 with s^2 = |r|^2 / (rows - p). Weighted (Gautier 1991): an unweighted fit
/// first, then w_r = 1 / sigma_j^2 with sigma_j the residual's standard deviation on the rows of
/// the row's DOF j, covariance (A^T W A)^-1. RaptorError when A has fewer rows than columns or
/// is rank deficient (its smallest pivot under 1e-12 of the largest).
LinearFit least_squares(const MatX& A, const VecX& b, const std::vector<int>& dof, int nv,
                        bool weighted = true);

/// The base parameters from observation rows: least_squares on the columns base.independent.
LinearFit fit_base_parameters(const BaseParameters& base, const ObservationRows& rows,
                              bool weighted = true);

/// How well A x predicts b: per DOF the RMS of b - A x and that RMS over the RMS of b, and the
/// whole residual's norm over b's.
struct PredictionError {
    VecX rms;       // dim nv
    VecX relative;  // dim nv
    double total_relative = 0.0;
};
PredictionError prediction_error(const MatX& A, const VecX& b, const std::vector<int>& dof, int nv,
                                 const VecX& x);
/// The same for base-parameter estimates on full-parameter rows.
PredictionError prediction_error(const BaseParameters& base, const ObservationRows& rows,
                                 const VecX& base_estimate);

}  // namespace RAPTOR

#endif
