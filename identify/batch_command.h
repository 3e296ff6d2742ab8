// SPDX-License-Identifier: MIT
// `identify batch`: fits every dataset of a list (a campaign) on threads or,
// with --mpi, on the ranks of an MPI job; writes one railid-fit/1 file per
// dataset and a railid-batch/1 summary.
#ifndef IDENTIFY_BATCH_COMMAND_H_
#define IDENTIFY_BATCH_COMMAND_H_

namespace CLI {
class App;
}  // namespace CLI

namespace railid::cli {

void AddBatchCommand(CLI::App& app);

}  // namespace railid::cli

#endif  // IDENTIFY_BATCH_COMMAND_H_
