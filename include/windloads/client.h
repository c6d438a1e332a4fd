/* windloads client, C interface (for solvers in C, or Fortran through iso_c_binding).
 * Same semantics as windloads/client.hpp.  Motions: 4 doubles per section (h, hdot, alpha,
 * alphadot; h down, alpha nose-up); loads: 3 doubles per section (drag, lift down, moment
 * nose-up, per unit span).  Functions return 0 on success, 1 on a timeout (a section did not
 * answer), 2 on any other error; wl_client_last_error says what. */
#ifndef WINDLOADS_CLIENT_H
#define WINDLOADS_CLIENT_H

#ifdef __cplusplus
extern "C" {
#endif

typedef struct wl_client wl_client;

/* dds_config may be NULL (default configuration); NULL is returned on failure. */
wl_client* wl_client_create(int n_sections, const int* section_ids, int domain, const char* dds_config, double timeout_s);
int wl_client_wait_for_sections(wl_client* c, double timeout_s);
int wl_client_exchange(wl_client* c, long long step, int iteration, double time, const double* motions, double* loads);
int wl_client_commit(wl_client* c, long long step, double* loads);
int wl_client_rollback(wl_client* c, long long step);
int wl_client_finish(wl_client* c);
const char* wl_client_last_error(const wl_client* c);
void wl_client_destroy(wl_client* c);

#ifdef __cplusplus
}
#endif

#endif
