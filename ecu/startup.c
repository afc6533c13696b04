/* Reset and fault handling for the MPS2 boards under QEMU: the vector table, FPU on, .bss
   cleared (QEMU loads .data in place with the ELF), semihosting's stdio, main, exit. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

extern uint32_t __bss_start__, __bss_end__, __stack_top;
extern int main(void);
extern void initialise_monitor_handles(void);

volatile uint32_t systick_wraps;

void Reset_Handler(void);
void Fault_Handler(void);
void SysTick_Handler(void);

__attribute__((section(".vectors"), used)) static void (*const vectors[16])(void) = {
    (void (*)(void))&__stack_top,
    Reset_Handler,
    Fault_Handler, /* NMI */
    Fault_Handler, /* HardFault */
    Fault_Handler, /* MemManage */
    Fault_Handler, /* BusFault */
    Fault_Handler, /* UsageFault */
    0, 0, 0, 0,
    Fault_Handler, /* SVCall */
    Fault_Handler, /* DebugMonitor */
    0,
    Fault_Handler, /* PendSV */
    SysTick_Handler,
};

void SysTick_Handler(void) { systick_wraps++; }

void Fault_Handler(void) {
    fprintf(stderr, "rfo-ecu: fault on the target\n");
    exit(3);
}

void Reset_Handler(void) {
    /* CP10 and CP11 full access: the FPU (single precision on the M4, double on the M7). */
    volatile uint32_t *cpacr = (uint32_t *)0xE000ED88u;
    *cpacr |= 0xFu << 20;
    __asm volatile("dsb\n\tisb");
    for (uint32_t *p = &__bss_start__; p < &__bss_end__; p++) *p = 0;
    initialise_monitor_handles();
    exit(main());
}
