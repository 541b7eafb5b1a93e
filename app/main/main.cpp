// slideview: a viewer for SLIDE scene files. See docs/usage.md.
#include <malloc.h>

#include <cstdio>

#include "main/app.h"
#include "main/cli.h"
#include "tcl/session.h"

#ifndef SLV_VERSION
#define SLV_VERSION "0.1.0"
#endif

int main(int argc, char** argv) {
  // Mesh rebuilds allocate and free large arrays every time a slider changes the
  // topology; keeping freed memory in the process (instead of returning it to the OS
  // and faulting it back in) makes those rebuilds several times cheaper.
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  slv::tcl::Session::init_process(argc > 0 ? argv[0] : "slideview");
  slv::app::Options options;
  std::string error;
  if (!slv::app::parse_command_line(argc, argv, &options, &error)) {
    // The one useful line, and where the rest is (the whole help buried it).
    std::fprintf(stderr, "slideview: %s\nusage: slideview [options] FILE.slf   (slideview --help for the options)\n",
                 error.c_str());
    return 2;
  }
  if (options.help) {
    std::fputs(slv::app::usage_text().c_str(), stdout);
    return 0;
  }
  if (options.version) {
    std::printf("slideview %s\n", SLV_VERSION);
    return 0;
  }
  slv::app::App app(options);
  if (!app.load()) return 1;
  return app.run();
}
