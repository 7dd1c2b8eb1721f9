#pragma once
/// cpp-httplib for `partsynth serve`. Include it through this header: httplib.h pulls in
/// <resolv.h>, whose `#define _res (*__res_state())` breaks Eigen headers included after it, so
/// Eigen comes first here.
#include <Eigen/Core>

#include <httplib.h>
