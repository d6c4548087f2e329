"""The dataset file format (badgr_learning.schema): what the writer refuses and what the reader refuses."""
import h5py
import numpy as np
import pytest

from badgr_learning import schema
from badgr_learning.dataset import WindowDataset, dataset_files
from learning_fixtures import LIMITS, write_h5


def _arrays(n):
    a = schema.empty_arrays()
    return {k: np.zeros((n,) + v.shape[1:], v.dtype) for k, v in a.items()}


def test_writer_refuses_arrays_that_do_not_fit(tmp_path):
    img = np.zeros((3, 96, 128, 3), np.uint8)
    with h5py.File(str(tmp_path / 'a.h5'), 'w') as f:
        bad = dict(_arrays(3), commands=np.zeros((3, 2), np.float64))       # float64 for float32
        with pytest.raises(schema.SchemaError, match='commands must be float32'):
            schema.write(f, img, bad, {'dt': 0.25, 'rate_hz': 4.0})
        short = dict(_arrays(3), done=np.zeros(2, bool))                    # 2 steps of 3
        with pytest.raises(schema.SchemaError, match=r'done must be bool \(3,\)'):
            schema.write(f, img, short, {'dt': 0.25, 'rate_hz': 4.0})
        missing = _arrays(3)
        del missing['gps']
        with pytest.raises(schema.SchemaError, match=r"missing \['gps'\]"):
            schema.write(f, img, missing, {'dt': 0.25, 'rate_hz': 4.0})
        with pytest.raises(schema.SchemaError, match='dt and rate_hz'):
            schema.write(f, img, _arrays(3), {'dt': 0.25})
        assert 'image' not in f                                              # nothing written


def test_reader_names_the_file_and_what_is_wrong(tmp_path):
    d = tmp_path / 'ds'
    d.mkdir()
    write_h5(str(d / 'good.h5'), [{'collision': [0, 0, 1]}])
    assert dataset_files(str(d)) == [str(d / 'good.h5')]
    with h5py.File(str(d / 'z_old.h5'), 'w') as f:                         # an older export
        schema.write(f, np.zeros((2, 96, 128, 3), np.uint8), _arrays(2), {'dt': 0.25, 'rate_hz': 4.0})
        f.attrs['version'] = 0
    with pytest.raises(schema.SchemaError, match=r'z_old.h5: dataset version 0, this software reads 1'):
        dataset_files(str(d))
    (d / 'z_old.h5').unlink()
    with h5py.File(str(d / 'z_other.h5'), 'w') as f:                       # someone else's HDF5
        f['x'] = np.zeros(3)
    with pytest.raises(schema.SchemaError, match=r"z_other.h5: not a BADGR dataset file \(format None"):
        dataset_files(str(d))
    (d / 'z_other.h5').write_bytes(b'not hdf5 at all')                      # a truncated or foreign file
    with pytest.raises(schema.SchemaError, match='z_other.h5: not an HDF5 file'):
        dataset_files(str(d))


def test_empty_file_is_valid_and_skipped(tmp_path):
    d = tmp_path / 'ds'
    d.mkdir()
    with h5py.File(str(d / 'empty.h5'), 'w') as f:
        schema.write(f, np.zeros((0, 96, 128, 3), np.uint8), schema.empty_arrays(),
                     {'dt': 0.25, 'rate_hz': 4.0})
    write_h5(str(d / 'one.h5'), [{'collision': [0, 1]}])
    files = dataset_files(str(d))
    assert files == [str(d / 'one.h5')]
    ds = WindowDataset(files, horizon=2, **LIMITS)
    assert len(ds) == 2 and ds.collision.tolist() == [False, True]
