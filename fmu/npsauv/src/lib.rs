//! NPS AUV II equations.
