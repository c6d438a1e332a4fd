/* A minimal solver in C on the windloads client: one rigid section in pitch (a torsional
 * oscillator, per unit span) coupled explicitly to section 1 of a span, 500 steps of 0.01 s.
 *
 *   I (alpha'' + 2 zeta w alpha' + w^2 alpha) = M(t)        (moment nose-up)
 *
 * Run: start the section nodes of a span (launch_scripts/span.sh --source-cmd ...), or see the
 * README.  Prints the last step's moment and the final rotation. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "windloads/client.h"

int main(int argc, char** argv) {
    int domain = argc > 1 ? atoi(argv[1]) : 0;
    const int sections[1] = {1};
    wl_client* c = wl_client_create(1, sections, domain, NULL, 30.0);
    if (!c) {
        fprintf(stderr, "example: cannot create the client\n");
        return 2;
    }
    if (wl_client_wait_for_sections(c, 30.0) != 0) {
        fprintf(stderr, "example: %s\n", wl_client_last_error(c));
        wl_client_destroy(c);
        return 3;
    }
    const double inertia = 1.0e6, w = 2.0 * 3.14159265358979 * 0.3, zeta = 0.005, dt = 0.01;
    double alpha = 0.01, rate = 0.0, loads[3] = {0, 0, 0};
    for (long long n = 0; n < 500; ++n) {
        const double motion[4] = {0.0, 0.0, alpha, rate};
        if (wl_client_exchange(c, n, 0, (double)n * dt, motion, loads) != 0) { /* explicit step */
            fprintf(stderr, "example: %s\n", wl_client_last_error(c));
            wl_client_destroy(c);
            return 3;
        }
        /* semi-implicit Euler on the oscillator with the wind moment */
        rate += dt * (loads[2] / inertia - 2.0 * zeta * w * rate - w * w * alpha);
        alpha += dt * rate;
    }
    wl_client_finish(c);
    printf("example: last moment %.3f N m/m, final rotation %.6f rad\n", loads[2], alpha);
    wl_client_destroy(c);
    return 0;
}
