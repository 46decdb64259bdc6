// GpioLines on libgpiod 2.x (Debian 13). A line request owns its own file descriptor, so the
// chip is closed as soon as the line is requested. libgpiod 2 has no lookup by label or by line
// name across chips; the chips are walked in /dev here, in name order.
#include "drivers/gpio/gpiod_lines.hpp"
#include "drivers/gpio/gpiod_messages.hpp"

#include <gpiod.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <utility>
#include <vector>

namespace handgrid::drivers {
namespace {

struct ChipCloser {
  void operator()(gpiod_chip* chip) const { gpiod_chip_close(chip); }
};
struct ChipInfoFree {
  void operator()(gpiod_chip_info* info) const { gpiod_chip_info_free(info); }
};
struct LineInfoFree {
  void operator()(gpiod_line_info* info) const { gpiod_line_info_free(info); }
};
struct SettingsFree {
  void operator()(gpiod_line_settings* settings) const { gpiod_line_settings_free(settings); }
};
struct LineConfigFree {
  void operator()(gpiod_line_config* config) const { gpiod_line_config_free(config); }
};
struct RequestConfigFree {
  void operator()(gpiod_request_config* config) const { gpiod_request_config_free(config); }
};
using Chip = std::unique_ptr<gpiod_chip, ChipCloser>;
using ChipInfo = std::unique_ptr<gpiod_chip_info, ChipInfoFree>;

struct OpenChip {
  Chip chip;
  std::string name;
  std::string label;
  std::size_t num_lines = 0;
};

OpenChip open_path(const std::string& path) {
  OpenChip open{Chip(gpiod_chip_open(path.c_str())), "", "", 0};
  if (!open.chip) return open;
  const ChipInfo info(gpiod_chip_get_info(open.chip.get()));
  if (!info) return {};
  open.name = gpiod_chip_info_get_name(info.get());
  open.label = gpiod_chip_info_get_label(info.get());
  open.num_lines = gpiod_chip_info_get_num_lines(info.get());
  return open;
}

std::vector<std::string> chip_paths() {
  std::vector<std::string> paths;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator("/dev", error)) {
    const std::string path = entry.path().string();
    if (entry.path().filename().string().rfind("gpiochip", 0) == 0 &&
        gpiod_is_gpiochip_device(path.c_str())) {
      paths.push_back(path);
    }
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

// The chip `wanted` names: a path, a chip name, a label or a number (as libgpiod 1's lookup
// takes them); empty is gpiochip0. A chip that is not there is reported as libgpiod 1 reports
// it, named as the board file gives it and with ENOENT, so both back ends say the same.
OpenChip open_chip(const std::string& wanted) {
  if (wanted.find('/') != std::string::npos) {
    OpenChip open = open_path(wanted);
    if (!open.chip) throw GpioError(gpiod_messages::no_chip(wanted, errno ? errno : ENODEV));
    return open;
  }
  const bool is_number = !wanted.empty() && std::all_of(wanted.begin(), wanted.end(), [](char c) {
    return c >= '0' && c <= '9';
  });
  const std::string name = wanted.empty() ? "gpiochip0" : is_number ? "gpiochip" + wanted : wanted;
  for (const auto& path : chip_paths()) {
    OpenChip open = open_path(path);
    if (open.chip && (open.name == name || (!is_number && open.label == wanted))) return open;
  }
  throw GpioError(gpiod_messages::no_chip(wanted.empty() ? name : wanted, ENOENT));
}

// The open chip and the offset of the line the spec names.
std::pair<OpenChip, unsigned> find_line(const LineSpec& spec) {
  if (!spec.line_name.empty()) {
    std::vector<OpenChip> chips;
    if (!spec.chip.empty()) {
      chips.push_back(open_chip(spec.chip));
    } else {
      for (const auto& path : chip_paths()) {
        OpenChip open = open_path(path);
        if (open.chip) chips.push_back(std::move(open));
      }
    }
    for (auto& open : chips) {
      const int offset =
          gpiod_chip_get_line_offset_from_name(open.chip.get(), spec.line_name.c_str());
      if (offset >= 0) return {std::move(open), static_cast<unsigned>(offset)};
    }
    throw GpioError(gpiod_messages::no_line_named(spec));
  }
  OpenChip open = open_chip(spec.chip);
  const unsigned offset = spec.offset.value_or(0);
  if (offset >= open.num_lines) {
    throw GpioError(gpiod_messages::offset_beyond_chip(open.name, offset, open.num_lines));
  }
  return {std::move(open), offset};
}

std::string current_user(gpiod_chip* chip, unsigned offset) {
  const std::unique_ptr<gpiod_line_info, LineInfoFree> info(gpiod_chip_get_line_info(chip, offset));
  if (!info) return "";
  const char* consumer = gpiod_line_info_get_consumer(info.get());
  return consumer ? consumer : "";
}

class GpiodV2Line : public OutputLine {
 public:
  GpiodV2Line(gpiod_line_request* request, unsigned offset) : request_(request), offset_(offset) {}
  ~GpiodV2Line() override { gpiod_line_request_release(request_); }

  bool set_active(bool active) override {
    return gpiod_line_request_set_value(
               request_, offset_, active ? GPIOD_LINE_VALUE_ACTIVE : GPIOD_LINE_VALUE_INACTIVE) ==
           0;
  }

 private:
  gpiod_line_request* request_;
  unsigned offset_;
};

class GpiodV2Lines : public GpioLines {
 public:
  explicit GpiodV2Lines(std::string consumer) : consumer_(std::move(consumer)) {}

  std::unique_ptr<OutputLine> request_output(const LineSpec& spec, bool active) override {
    auto [open, offset] = find_line(spec);
    const std::unique_ptr<gpiod_line_settings, SettingsFree> settings(gpiod_line_settings_new());
    const std::unique_ptr<gpiod_line_config, LineConfigFree> line_config(gpiod_line_config_new());
    const std::unique_ptr<gpiod_request_config, RequestConfigFree> request_config(
        gpiod_request_config_new());
    if (!settings || !line_config || !request_config) {
      throw GpioError("out of memory while requesting " + describe(spec));
    }
    gpiod_line_settings_set_direction(settings.get(), GPIOD_LINE_DIRECTION_OUTPUT);
    gpiod_line_settings_set_active_low(settings.get(), spec.active_low);
    // The output value is logical: the kernel applies active-low to it as to later writes.
    gpiod_line_settings_set_output_value(
        settings.get(), active ? GPIOD_LINE_VALUE_ACTIVE : GPIOD_LINE_VALUE_INACTIVE);
    if (gpiod_line_config_add_line_settings(line_config.get(), &offset, 1, settings.get()) != 0) {
      throw GpioError(gpiod_messages::request_refused(spec, open.name, offset, errno, ""));
    }
    gpiod_request_config_set_consumer(request_config.get(), consumer_.c_str());
    gpiod_line_request* request =
        gpiod_chip_request_lines(open.chip.get(), request_config.get(), line_config.get());
    if (!request) {
      const int error_number = errno;
      throw GpioError(gpiod_messages::request_refused(spec, open.name, offset, error_number,
                                                      current_user(open.chip.get(), offset)));
    }
    return std::make_unique<GpiodV2Line>(request, offset);
  }

 private:
  std::string consumer_;
};

}  // namespace

std::unique_ptr<GpioLines> make_gpiod_lines(const std::string& consumer) {
  return std::make_unique<GpiodV2Lines>(consumer);
}

}  // namespace handgrid::drivers
