/* phi_1..phi_5 of exponential integrators, for the exact steps of the Mass and Lag test FMUs. */
#ifndef PHIS_H
#define PHIS_H

/* phi_k(z) = sum_{n>=0} (-z)^n/(n+k)! for k = 1..5 and z >= 0, so that
 *   h^k phi_k(a h) = integral_0^h e^{-a (h - s)} s^(k-1)/(k-1)! ds,
 * phi_1(z) = (1 - e^{-z})/z, phi_{k+1}(z) = (1/k! - phi_k(z))/z, phi_k(0) = 1/k!. Below z = 1 the
 * series (25 terms: the last is below 1/25! < 1e-25); from z = 1 on the recursion, which then
 * loses at most a few bits. */
#define PHIS 5
void phis(double z, double phi[PHIS]);

#endif
