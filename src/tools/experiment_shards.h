// Batches split over machines (lm_experiment --shard K/N) and put back together
// (lm_experiment merge): what a shard writes to its folder, and how a merge reads and checks it.
//   DIR/shard.txt  the shard's manifest: its part K/N and every option that defines the batch
//   DIR/rows.csv   every figure of its trials the reports read, one line a trial, for each batch
//                  the experiment runs (the main one, each deviation, each sweep value)
#ifndef LM_NAV_TOOLS_EXPERIMENT_SHARDS_H
#define LM_NAV_TOOLS_EXPERIMENT_SHARDS_H

#include <string>
#include <utility>
#include <vector>

#include "lm_nav/lab/experiment.h"

namespace lm_nav
{
namespace tools
{
/// Option names and values as given, in a fixed order ("trials", "50"); absent options are left out.
using Fields = std::vector<std::pair<std::string, std::string>>;

struct ShardManifest
{
  std::string dir;
  int index = 1;
  int count = 1;
  Fields fields;
};

/// "K/N" to the shard's part; throws cli::UsageError naming `option`.
std::pair<int, int> parseShard(const std::string& option, const std::string& text);
/// The manifest's text; throws std::invalid_argument for a value with a line break.
std::string manifestText(const ShardManifest& m);
/// Reads DIR/shard.txt; throws std::runtime_error naming the file, line and field.
ShardManifest readManifest(const std::string& dir);
/// Refuses shards of different configurations (naming the folder and the field), a part given
/// twice and a part missing. The shards come back sorted by part.
void checkShards(std::vector<ShardManifest>& shards);
/// A digest of each file a run reads, as (field, path) pairs give them ("digest-world", path):
/// the field with the file's FNV-1a (64 bits, in hex), so that a merge notices a file changed
/// since the shards ran. Throws std::runtime_error naming a file that cannot be read.
Fields fileDigests(const Fields& files);
/// Refuses a merge (std::runtime_error naming the shard's folder, the field and both digests)
/// when a digest of `now` differs from the one `shard` recorded, or was not recorded.
void checkDigests(const ShardManifest& shard, const Fields& now);
/// A digest field, which a tool's options leave to checkDigests.
bool isDigestField(const std::string& key);

/// One batch the experiment runs: its name in rows.csv and its trials per kind.
struct BatchShape
{
  std::string name;
  size_t trials = 0;
};
/// The rows of one shard's batch, as rows.csv lines.
std::string rowsText(const std::string& batch, const std::vector<lab::TrialRow>& rows,
                     const std::vector<lab::WorldKind>& kinds);
/// rows.csv's first line.
std::string rowsHeader();
/// Every shard's rows put back in the order one run gives them, one vector per batch of `shapes`.
/// A row outside its shard's part, given twice or missing is refused, naming the file and field.
std::vector<std::vector<lab::TrialRow>> mergeRows(const std::vector<ShardManifest>& shards,
                                                  const std::vector<BatchShape>& shapes,
                                                  const std::vector<lab::WorldKind>& kinds, uint64_t first_seed);

}  // namespace tools
}  // namespace lm_nav

#endif  // LM_NAV_TOOLS_EXPERIMENT_SHARDS_H
