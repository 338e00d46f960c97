/* Memory of QEMU's MPS2 boards (mps2-an386: Cortex-M4, mps2-an500: Cortex-M7): code and constants
   in ZBT SSRAM1 at 0 (QEMU loads the ELF there and takes the initial stack pointer and reset
   vector from address 0), data, heap and stack in ZBT SSRAM2/3. A real part has its own script;
   what the images need from it is the same: .vectors first, .data copied from its load address,
   .bss zeroed, the init array, and the symbols that startup.cpp reads. */
/* The boards have 4 MB of each; an image that must fit a smaller part links with its budget
   (-Wl,--defsym=birp_code_length=64K,--defsym=birp_ram_length=128K), and the link fails if
   text, rodata and data's load image overflow CODE, or data and bss overflow RAM; the stack then
   starts at the top of the smaller RAM. */
MEMORY
{
  CODE (rx)  : ORIGIN = 0x00000000, LENGTH = DEFINED(birp_code_length) ? birp_code_length : 4M
  RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = DEFINED(birp_ram_length) ? birp_ram_length : 4M
}

ENTRY(birp_reset)

SECTIONS
{
  .vectors : { KEEP(*(.vectors)) } > CODE

  .text :
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
  } > CODE

  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > CODE
  .ARM.exidx :
  {
    __exidx_start = .;  /* what libgcc's unwinder reads, should one ever be linked in */
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > CODE

  /* Static constructors; destructors never run (the images end by semihosting exit). */
  .init_array :
  {
    birp_init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    birp_init_array_end = .;
  } > CODE

  .data : ALIGN(8)
  {
    birp_data_start = .;
    *(.data .data.*)
    . = ALIGN(8);
    birp_data_end = .;
  } > RAM AT > CODE
  birp_data_load = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(8)
  {
    birp_bss_start = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(8);
    birp_bss_end = .;
  } > RAM

  /* newlib's sbrk grows the heap from `end` (only the check image's oracles could use one). */
  end = .;
  birp_stack_top = ORIGIN(RAM) + LENGTH(RAM);
}
