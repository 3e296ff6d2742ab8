// SPDX-License-Identifier: MIT
// Everything a program using railid needs, in one include (target
// railid::railid): parameters and their files, the coupled model and its
// frequency responses, spectra and stability, record synthesis, fits and
// design studies with their result files, simulate and the fit set-up from
// files. Finer-grained users include the headers of one layer and link its
// target (docs/architecture.md). distributed/task_map.h declares MpiMap
// too; a program that calls it links railid::mpi.
#ifndef RAILID_RAILID_H_
#define RAILID_RAILID_H_

// core, model
#include "railid/core/error.h"
#include "railid/coupled/characteristic.h"
#include "railid/coupled/static_solution.h"
#include "railid/data/dataset.h"
#include "railid/irregularity/irregularity.h"
#include "railid/params/parameters.h"
// engines
#include "railid/fe/fe_record.h"
#include "railid/response/fast_frf.h"
#include "railid/response/frf.h"
#include "railid/response/record.h"
#include "railid/spectrum/spectrum.h"
#include "railid/spectrum/stability.h"
// inference
#include "railid/design/study.h"
#include "railid/identification/fit.h"
#include "railid/identification/line_profile.h"
// io
#include "railid/io/dataset_json.h"
#include "railid/io/fit_json.h"
#include "railid/io/irregularity_json.h"
#include "railid/io/params_json.h"
#include "railid/io/spectrum_json.h"
#include "railid/io/study_json.h"
// workflows
#include "railid/distributed/task_map.h"
#include "railid/workflows/fit_input.h"
#include "railid/workflows/simulate.h"

#endif  // RAILID_RAILID_H_
