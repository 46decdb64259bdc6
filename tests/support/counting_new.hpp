// A test binary that links handgrid_test_counting_new has every global operator new counted, in
// every thread, so that a test can prove a code path allocates nothing once warmed up.
#pragma once

namespace handgrid::test {

// Allocations through the global operator new since the program started.
long allocations_so_far();

}  // namespace handgrid::test
