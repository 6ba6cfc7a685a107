// Everything public in one include: every header of include/wrenchcert/.
// The find_package consumer test (tests/consumer/) checks that none is
// missing.  Smaller includes compile faster; wrenchcert::core users should
// include only the core headers they need (error, rational, linalg, model,
// pyramid, case_io, certificate_check, validate, version).
#pragma once

#include "wrenchcert/analyze.h"
#include "wrenchcert/box_truncation.h"
#include "wrenchcert/bracket.h"
#include "wrenchcert/case_io.h"
#include "wrenchcert/certificate.h"
#include "wrenchcert/certificate_check.h"
#include "wrenchcert/crosscheck.h"
#include "wrenchcert/draw.h"
#include "wrenchcert/error.h"
#include "wrenchcert/exact_json.h"
#include "wrenchcert/export.h"
#include "wrenchcert/fixtures.h"
#include "wrenchcert/input_limits.h"
#include "wrenchcert/internal_force.h"
#include "wrenchcert/linalg.h"
#include "wrenchcert/measures.h"
#include "wrenchcert/model.h"
#include "wrenchcert/polyhedron.h"
#include "wrenchcert/pyramid.h"
#include "wrenchcert/quality.h"
#include "wrenchcert/rational.h"
#include "wrenchcert/report.h"
#include "wrenchcert/stability.h"
#include "wrenchcert/sweep.h"
#include "wrenchcert/validate.h"
#include "wrenchcert/version.h"
// Scale-out (docs/scale-out.md).
#include "wrenchcert/batch.h"
#include "wrenchcert/certify.h"
#include "wrenchcert/merge.h"
#include "wrenchcert/shard.h"
#include "wrenchcert/sweep_shard.h"
