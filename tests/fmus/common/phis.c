/* See phis.h. */
#include <math.h>

#include "phis.h"

void phis(double z, double phi[PHIS]) {
    if (z < 1) {
        double fact = 1; /* k! */
        int k, n;
        for (k = 1; k <= PHIS; k++) {
            double term, sum = 0;
            fact *= k;
            term = 1 / fact;
            for (n = 0; n < 25; n++) {
                sum += term;
                term *= -z / (n + k + 1);
            }
            phi[k - 1] = sum;
        }
    } else {
        phi[0] = -expm1(-z) / z;
        phi[1] = (1 - phi[0]) / z;
        phi[2] = (0.5 - phi[1]) / z;
        phi[3] = (1.0 / 6 - phi[2]) / z;
        phi[4] = (1.0 / 24 - phi[3]) / z;
    }
}
