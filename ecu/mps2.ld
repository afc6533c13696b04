/* The MPS2 boards' ZBT SSRAM1 (QEMU's mps2-an386, Cortex-M4, and mps2-an500, Cortex-M7): 4 MB at
   address 0, where the vector table is read at reset. Code, data, heap and stack all live in it.
   The heap (newlib's sbrk grows it from `end`, up to the stack pointer: stdio's buffers) has a
   region of its own below the stack's, so that run.c can paint the stack without touching it. */
MEMORY
{
    RAM (rwx) : ORIGIN = 0x00000000, LENGTH = 4M
}

HEAP_SIZE = 0x10000;
STACK_SIZE = 0x100000;

SECTIONS
{
    .text :
    {
        KEEP(*(.vectors))
        *(.text*)
        *(.rodata*)
        . = ALIGN(8);
    } > RAM

    .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > RAM

    .data :
    {
        . = ALIGN(8);
        *(.data*)
        . = ALIGN(8);
    } > RAM

    .bss (NOLOAD) :
    {
        . = ALIGN(8);
        __bss_start__ = .;
        *(.bss*)
        *(COMMON)
        . = ALIGN(8);
        __bss_end__ = .;
    } > RAM

    .heap (NOLOAD) :
    {
        end = .;
        __end__ = .;
        . = . + HEAP_SIZE;
    } > RAM

    .stack (NOLOAD) :
    {
        . = ALIGN(8);
        __stack_bottom = .;
        . = . + STACK_SIZE;
        __stack_top = .;
    } > RAM
}
