/* A QEMU TCG plugin that counts the guest instructions a program executes and prints the total
 * when it exits ("instructions N"). Debian ships qemu-user with plugin support but no plugin
 * files; scripts/count-arm64-instructions.sh builds this one against qemu-plugin.h from Debian's
 * qemu source package. Counting per translated block (one inline add of the block's length) keeps
 * the emulation fast; the handgrid pipeline is single-threaded, so the shared counter is exact. */
#include <qemu-plugin.h>

#include <inttypes.h>
#include <stdio.h>

QEMU_PLUGIN_EXPORT int qemu_plugin_version = QEMU_PLUGIN_VERSION;

static uint64_t executed_instructions;

static void on_block_translated(qemu_plugin_id_t id, struct qemu_plugin_tb* tb) {
  (void)id;
  qemu_plugin_register_vcpu_tb_exec_inline(tb, QEMU_PLUGIN_INLINE_ADD_U64, &executed_instructions,
                                           qemu_plugin_tb_n_insns(tb));
}

static void on_exit(qemu_plugin_id_t id, void* unused) {
  (void)id;
  (void)unused;
  char line[64];
  snprintf(line, sizeof line, "instructions %" PRIu64 "\n", executed_instructions);
  qemu_plugin_outs(line);
}

QEMU_PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t* info, int argc,
                                           char** argv) {
  (void)info;
  (void)argc;
  (void)argv;
  qemu_plugin_register_vcpu_tb_trans_cb(id, on_block_translated);
  qemu_plugin_register_atexit_cb(id, on_exit, NULL);
  return 0;
}
