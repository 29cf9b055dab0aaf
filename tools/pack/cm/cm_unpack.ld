/* cm_unpack's layout: its code and constants in one read-only segment from
 * the file's first byte (the ELF and program headers included), so the
 * file's length is cm_file_end - cm_file_start and cm_pack's stream can
 * follow it; the model's memory in a writable one with no file bytes; a
 * stack that is not executable. */ 
ENTRY(_start)
PHDRS {
    code PT_LOAD FILEHDR PHDRS FLAGS(5);
    memory PT_LOAD FLAGS(6);
    stack PT_GNU_STACK FLAGS(6);
}
SECTIONS {
    . = 0x10000;
    cm_file_start = .;
    . += SIZEOF_HEADERS;
    .text : { *(.text*) *(.rodata*) *(.data*) } :code
    cm_file_end = .;
    . = ALIGN(0x1000);
    .bss (NOLOAD) : { *(.bss*) *(COMMON) } :memory
    /DISCARD/ : { *(.comment) *(.note*) *(.eh_frame*) }
}
