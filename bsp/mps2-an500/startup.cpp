// Vector table and reset handler for the mps2-an500 (Cortex-M7).
#include <cstdint>

#include "board.hpp"
#include "platform/assert.hpp"

extern "C" {
extern std::uint32_t __data_start, __data_end, __data_load, __bss_start, __bss_end, __stack_top,
    __stack_limit;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
int main();
void Reset_Handler();
void SysTick_Handler();
void NMI_Handler();
}

namespace {
[[noreturn]] void unexpected_exception() {
  rovernav::platform::fatal(__FILE__, __LINE__, "unexpected exception or fault");
}
}  // namespace

extern "C" void HardFault_Handler() {
  rovernav::platform::fatal(__FILE__, __LINE__, "hard fault");
}

using Vector = void (*)();
// 16 core exceptions; the image uses no external interrupts.
__attribute__((section(".vectors"), used)) const Vector g_vectors[16] = {
    reinterpret_cast<Vector>(&__stack_top),
    Reset_Handler,
    NMI_Handler,  // the watchdog
    HardFault_Handler,
    unexpected_exception,  // MemManage
    unexpected_exception,  // BusFault
    unexpected_exception,  // UsageFault
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    unexpected_exception,  // SVCall
    unexpected_exception,  // DebugMonitor
    nullptr,
    unexpected_exception,  // PendSV
    SysTick_Handler,
};

extern "C" void Reset_Handler() {
  // Enable the FPU (CP10, CP11 full access) before any floating-point instruction runs.
  volatile auto* cpacr = reinterpret_cast<volatile std::uint32_t*>(0xE000ED88);
  *cpacr |= (0xFU << 20);
  __asm volatile("dsb\n isb" ::: "memory");

  // Paint the stack below this frame, for stack_used_bytes().
  std::uint32_t* const here = reinterpret_cast<std::uint32_t*>(__builtin_frame_address(0)) - 16;
  for (std::uint32_t* p = &__stack_limit; p < here; ++p) {
    *p = rovernav::bsp::kStackPaint;
  }
  const std::uint32_t* load = &__data_load;
  for (std::uint32_t* p = &__data_start; p < &__data_end; ++p, ++load) {
    *p = *load;
  }
  for (std::uint32_t* p = &__bss_start; p < &__bss_end; ++p) {
    *p = 0;
  }
  for (void (**ctor)() = __init_array_start; ctor < __init_array_end; ++ctor) {
    (*ctor)();
  }
  const int status = main();
  (void)status;
  rovernav::platform::fatal(__FILE__, __LINE__, "main returned");
}
