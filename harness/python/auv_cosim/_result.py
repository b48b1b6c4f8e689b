"""The values of one run: a column per recorded `instance.variable` and per probe."""


class Result:
    """What `auv_cosim.run` returns.

    time: the communication points [s] (numpy float64).
    result["plant.z"]: any column (a recorded `instance.variable` or a probe) as a numpy array.
    columns: the names, `time` first, in the order of the CLI's CSV header.
    metrics: the scenario's `[[metrics]]` figures, one dict each in the file's order: `kind`
        "step", `signal`, `step_time`, `rise` [s], `settling` [s], `overshoot` [%], `initial`,
        `final` (None where a level was never reached; all figures None when the signal never
        stepped); then its `[[manoeuvre]]` figures, one dict each: `kind` ("turning_circle" or
        "zigzag"), `name`, `execute_time` [s] and the ITTC figures by name in SI units (turning
        circle: `advance`, `transfer`, `tactical_diameter`, `time_to_90`, `time_to_180`,
        `steady_turning_diameter`, `steady_speed`, `speed_loss`, `steady_yaw_rate`,
        `drift_angle`; zigzag: `initial_turning_time`, `first_overshoot`, `second_overshoot`,
        `period`), None where the run does not reach one.
    terminated: None, or when an FMU ended the simulation itself before the stop time, a dict
        with its `instance`, the `time` it ended at (the last row's) and its `message`.
    stats: the run's statistics, as `auv-cosim run --stats` writes them: `wall_s`,
        `simulated_s`, `real_time_factor`, `base_steps`, `fmu_steps` and per instance (in
        `instances`) `instance`, `model_identifier`, `do_step_calls`, `timed_calls`,
        `do_step_total_s`, `do_step_max_s`, `do_step_mean_s`, `get_set_total_s`, `share` (of the
        wall time). The times are sampled (`timed_calls` of the calls), the counts exact.
    """

    def __init__(self, columns, values, metrics, terminated=None, stats=None):
        self.columns = list(columns)
        self._index = {name: i for i, name in enumerate(self.columns)}
        self._values = values
        self.metrics = metrics
        self.terminated = terminated
        self.stats = stats

    @property
    def time(self):
        return self._values[0]

    def __getitem__(self, name):
        try:
            return self._values[self._index[name]]
        except KeyError:
            raise KeyError(f"{name!r} is not a column of this result (columns: {', '.join(self.columns)})") from None

    def __contains__(self, name):
        return name in self._index

    def __len__(self):
        """The number of rows (communication points)."""
        return self._values.shape[1]

    def __repr__(self):
        n = len(self)
        end = f", t = {self.time[0]:g} .. {self.time[-1]:g} s" if n else ""
        return f"<auv_cosim.Result: {n} rows, {len(self.columns) - 1} columns{end}>"

    def to_pandas(self):
        """A pandas DataFrame with one column per name, `time` included (needs pandas)."""
        import pandas

        return pandas.DataFrame({name: self._values[i] for i, name in enumerate(self.columns)})
