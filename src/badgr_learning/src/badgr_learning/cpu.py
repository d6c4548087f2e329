"""What this CPU can do natively, from /proc/cpuinfo's flags: whether bfloat16 arithmetic runs in hardware
(AVX512-BF16 or AMX-BF16) or would be emulated (on an AVX2-only CPU training ran 33 samples/s in bf16
against 223 in fp32)."""

NATIVE_BF16_FLAGS = ('avx512_bf16', 'amx_bf16')


def cpu_flags(cpuinfo='/proc/cpuinfo'):
    """The set of flags of the first processor in cpuinfo; empty when it cannot be read."""
    try:
        with open(cpuinfo) as f:
            for line in f:
                if line.startswith('flags'):
                    return set(line.split(':', 1)[1].split())
    except OSError:
        pass
    return set()


def native_bf16(flags=None):
    """True where the CPU has one of NATIVE_BF16_FLAGS."""
    return bool(set(NATIVE_BF16_FLAGS) & (cpu_flags() if flags is None else set(flags)))


def require_native_bf16(flags=None):
    """Raises RuntimeError naming the missing CPU flags where bfloat16 would be emulated."""
    if not native_bf16(flags):
        raise RuntimeError('bf16_autocast: bfloat16 would be emulated on this CPU (no %s flag in '
                           '/proc/cpuinfo; emulated it trained 7x slower than fp32): set bf16_autocast: '
                           'false, or train on a CPU with AVX512-BF16 / AMX or on a GPU'
                           % ' or '.join(NATIVE_BF16_FLAGS))
