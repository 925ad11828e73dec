//! Sorting without a copy of the standard library's sort for every element type.
//!
//! Each `sort_by` of a new element type compiles its own driftsort or ipnsort, about 5 KB of
//! WebAssembly each (measured with a name-section dump of the page's build); the page had five.
//! Lists of events go through [`sort_by_time`], which sorts one shared `(f64, u32)` type; the
//! few elements of a step's breaks or a pixel column's extremes go through
//! [`insertion_sort_by`].

/// Sorts `items` by the time `tau` gives each (`f64::total_cmp`), keeping the order of equal
/// times (a stable sort): it sorts (time, index) pairs, then moves the items into that order.
pub fn sort_by_time<T>(items: &mut Vec<T>, tau: impl Fn(&T) -> f64) {
    let mut order: Vec<(f64, u32)> = items
        .iter()
        .enumerate()
        .map(|(i, item)| (tau(item), i as u32))
        .collect();
    sort_pairs(&mut order);
    let mut slots: Vec<Option<T>> = items.drain(..).map(Some).collect();
    items.extend(order.iter().filter_map(|&(_, i)| slots[i as usize].take()));
}

/// The one sort the event lists share: by time, then by first position.
#[inline(never)]
fn sort_pairs(order: &mut [(f64, u32)]) {
    order.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
}

/// Sorts a handful of elements in place, stable, by `less` (insertion sort: quadratic, so only
/// for lists of a few elements).
pub fn insertion_sort_by<T>(v: &mut [T], less: impl Fn(&T, &T) -> bool) {
    for i in 1..v.len() {
        let mut j = i;
        while j > 0 && less(&v[j], &v[j - 1]) {
            v.swap(j, j - 1);
            j -= 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sort_by_time_orders_by_time_and_keeps_ties_in_place() {
        let mut v = vec![
            (3.0, 'a'),
            (1.0, 'b'),
            (3.0, 'c'),
            (-0.5, 'd'),
            (1.0, 'e'),
            (f64::NAN, 'f'),
        ];
        sort_by_time(&mut v, |p| p.0);
        let letters: String = v.iter().map(|p| p.1).collect();
        // total_cmp puts a positive NaN last.
        assert_eq!(letters, "dbeacf");
        let mut empty: Vec<(f64, char)> = Vec::new();
        sort_by_time(&mut empty, |p| p.0);
        assert!(empty.is_empty());
    }

    #[test]
    fn sort_by_time_agrees_with_the_standard_stable_sort() {
        // A deterministic scramble with many ties.
        let mut v: Vec<(f64, usize)> = (0..500).map(|i| (((i * 7919) % 37) as f64, i)).collect();
        let mut expected = v.clone();
        expected.sort_by(|a, b| a.0.total_cmp(&b.0));
        sort_by_time(&mut v, |p| p.0);
        assert_eq!(v, expected);
    }

    #[test]
    fn insertion_sort_is_stable_and_sorts() {
        let mut v = [(2, 'a'), (0, 'b'), (2, 'c'), (1, 'd'), (0, 'e')];
        insertion_sort_by(&mut v, |a, b| a.0 < b.0);
        assert_eq!(v, [(0, 'b'), (0, 'e'), (1, 'd'), (2, 'a'), (2, 'c')]);
        let mut one = [5];
        insertion_sort_by(&mut one, |a, b| a < b);
        assert_eq!(one, [5]);
    }
}
