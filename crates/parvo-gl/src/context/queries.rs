//! Occlusion queries (GL 1.5 §4.1.6, §6.1.12): glGenQueries,
//! glDeleteQueries, glIsQuery, glBeginQuery, glEndQuery and the query
//! objects' results.
//!
//! While a GL_SAMPLES_PASSED query is active every draw counts the
//! fragments that pass the depth test (`DrawState::count_samples`, one
//! sample per pixel); glEndQuery takes the difference of the framebuffer's
//! count since glBeginQuery as the object's result. Drawing is synchronous,
//! so a result is available as soon as glEndQuery returns.

use super::{Context, GlError, GlResult};
use std::collections::{BTreeMap, BTreeSet};

/// The query target (GL 1.5 has one).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum QueryTarget {
    /// GL_SAMPLES_PASSED.
    SamplesPassed,
}

/// The query names and objects of a context.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct QueryState {
    /// Names handed out by glGenQueries and not yet deleted (a name
    /// becomes an object at its first glBeginQuery).
    reserved: BTreeSet<u32>,
    /// The query objects and their results (the samples counted).
    results: BTreeMap<u32, u64>,
    /// The active query: its name and the framebuffer's count at
    /// glBeginQuery.
    active: Option<(u32, u64)>,
}

impl QueryState {
    /// The name of the active GL_SAMPLES_PASSED query, or 0 (GL_CURRENT_QUERY).
    pub fn current(&self) -> u32 {
        self.active.map_or(0, |(name, _)| name)
    }

    /// Whether draws count samples now.
    pub fn counting(&self) -> bool {
        self.active.is_some()
    }
}

impl Context {
    /// glGenQueries: `n` unused names (GL_INVALID_VALUE for a negative `n`).
    pub fn gen_queries(&mut self, n: i32) -> GlResult<Vec<u32>> {
        self.command(|c| {
            if n < 0 {
                return Err(GlError::InvalidValue);
            }
            let q = &mut c.state.queries;
            let mut names = Vec::with_capacity(n as usize);
            let mut next = 1u32;
            while names.len() < n as usize {
                if !q.reserved.contains(&next) && !q.results.contains_key(&next) {
                    names.push(next);
                }
                next = next.checked_add(1).ok_or(GlError::OutOfMemory)?;
            }
            q.reserved.extend(names.iter().copied());
            Ok(names)
        })
    }

    /// glDeleteQueries: unknown names and 0 are ignored; deleting the
    /// active query ends it (its name is free at once, §4.1.6).
    pub fn delete_queries(&mut self, names: &[u32]) -> GlResult {
        self.command(|c| {
            let q = &mut c.state.queries;
            for name in names {
                if q.active.is_some_and(|(active, _)| active == *name) {
                    q.active = None;
                }
                q.reserved.remove(name);
                q.results.remove(name);
            }
            Ok(())
        })
    }

    /// glIsQuery: whether `name` is a query object (a name from
    /// glGenQueries becomes one at its first glBeginQuery).
    pub fn is_query(&mut self, name: u32) -> GlResult<bool> {
        self.command(|c| {
            let q = &c.state.queries;
            Ok(q.results.contains_key(&name) || q.active.is_some_and(|(a, _)| a == name))
        })
    }

    /// glBeginQuery: GL_INVALID_OPERATION for name 0 or while a query is
    /// active on the target.
    pub fn begin_query(&mut self, _target: QueryTarget, name: u32) -> GlResult {
        self.command(|c| {
            if name == 0 || c.state.queries.active.is_some() {
                return Err(GlError::InvalidOperation);
            }
            let start = c.framebuffer.samples_passed();
            let q = &mut c.state.queries;
            q.reserved.remove(&name);
            q.results.remove(&name);
            q.active = Some((name, start));
            Ok(())
        })
    }

    /// glEndQuery: GL_INVALID_OPERATION when no query is active on the
    /// target; else the active query's result is the samples counted since
    /// its glBeginQuery.
    pub fn end_query(&mut self, _target: QueryTarget) -> GlResult {
        self.command(|c| {
            let Some((name, start)) = c.state.queries.active.take() else {
                return Err(GlError::InvalidOperation);
            };
            let count = c.framebuffer.samples_passed() - start;
            c.state.queries.results.insert(name, count);
            Ok(())
        })
    }

    /// GL_QUERY_RESULT of query object `name`: GL_INVALID_OPERATION if it
    /// is not a query object or is the active one.
    pub fn query_result(&mut self, name: u32) -> GlResult<u64> {
        self.command(|c| {
            let q = &c.state.queries;
            if q.active.is_some_and(|(a, _)| a == name) {
                return Err(GlError::InvalidOperation);
            }
            q.results
                .get(&name)
                .copied()
                .ok_or(GlError::InvalidOperation)
        })
    }
}
