// rosbag2 bag directories: the input is "<metadata.yaml>\0<in.mcap>", written into bag/, beside
// which lie outside.mcap (not a bag) and, in bag/, link.bag, a link to it. Whatever
// relative_file_paths lists ("../outside.mcap", an absolute path, "link.bag", ...), no file
// outside the bag directory may be opened: an error about outside.mcap aborts, unless it is the
// one saying that a link leads out of the directory.
#include "fuzz_support.hpp"

UAVTRACK_FUZZ_TARGET(bag_dir) {
  using namespace uavtrack;
  namespace fs = std::filesystem;
  const auto [metadata, bag_bytes] = fuzz::split_at_nul(fuzz::as_text(data, size));
  const fs::path root = fuzz::scratch_dir() / "bag_dir", bag = root / "bag";
  fs::remove_all(root);
  fs::create_directories(bag);
  fuzz::write_file(root / "outside.mcap", "outside the bag directory");
  fuzz::write_file(bag / "metadata.yaml", metadata);
  fuzz::write_file(bag / "in.mcap", bag_bytes);
  fs::create_symlink("../outside.mcap", bag / "link.bag");
  const fs::path outside = fs::canonical(root / "outside.mcap");
  return fuzz::guarded([&] {
    try {
      (void)import_rosbag2(bag, fuzz::scratch_dir() / "imported", fuzz::bag_options(size));
    } catch (const InputError& e) {
      std::error_code ec;
      if (fs::weakly_canonical(e.file(), ec) == outside && e.where() != "bag directory") {
        std::fprintf(stderr, "opened a file outside the bag directory: %s\n", e.what());
        std::abort();
      }
      throw;
    }
  });
}
