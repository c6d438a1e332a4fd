# A C solver's own Makefile against the installed windloads C client, found by pkg-config
# (PKG_CONFIG_PATH=<prefix>/lib/pkgconfig).  The rpath lets the program run from a prefix that is
# not on the loader's path.
CFLAGS += -std=c11 -Wall -Wextra $(shell pkg-config --cflags windloads-client)
LDLIBS += $(shell pkg-config --libs windloads-client) -lm
LDFLAGS += -Wl,-rpath,$(shell pkg-config --variable=libdir windloads-client)

pitch_solver: pitch_solver.c
	$(CC) $(CFLAGS) -o $@ $< $(LDFLAGS) $(LDLIBS)
