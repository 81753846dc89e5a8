// placeholder until the runtime lands
namespace recoverdyn::runtime { int version() { return 1; } }
